// facestyler generic-head: export the generic head (OBJ with skin and eyes + the
// semantic JSON), or check another head and its semantics load.
#include "commands.h"
#include "core/error.h"
#include "head/generic_head.h"
#include "mesh/mesh_import.h"

#include <cstdio>
#include <memory>

namespace facestyler::cli {

struct GenericHeadArgs {
  std::string exportDir, mesh, semantics;
};

Command addGenericHeadCommand(CLI::App& app, const GlobalOptions&) {
  auto a = std::make_shared<GenericHeadArgs>();
  CLI::App* sub = app.add_subcommand("generic-head", "Export the generic head and its semantics, or check another one");
  sub->add_option("--export", a->exportDir, "Write head.obj (skin, eyes) and head.semantics.json into this directory");
  sub->add_option("--mesh", a->mesh, "Check this head mesh (with --semantics)");
  sub->add_option("--semantics", a->semantics, "Its semantic JSON file");
  sub->footer(
      "Examples:\n  facestyler generic-head --export generic/\n  facestyler generic-head --mesh other.obj --semantics "
      "other.semantics.json");
  return {
      sub, [a] {
        const GenericHead head = a->mesh.empty() ? makeHumanHead() : loadGenericHead(a->mesh, a->semantics);
        if (!a->exportDir.empty()) {
          std::filesystem::create_directories(a->exportDir);
          const std::filesystem::path dir(a->exportDir);
          writeObj(dir / "head.obj", {{"skin", &head.skin}, {"left_eye", &head.leftEye}, {"right_eye", &head.rightEye}},
                   "Face Styler generic head");
          writeSemantics(dir / "head.semantics.json", head);
        }
        size_t onSkin = 0;
        for (int32_t v : head.fdpVertex) onSkin += v >= 0;
        std::printf("generic head: %zu vertices, %zu triangles, %zu of 84 FDPs on the skin, eyes %zu + %zu vertices\n",
                    head.skin.vertices.size(), head.skin.triangleCount(), onSkin, head.leftEye.vertices.size(),
                    head.rightEye.vertices.size());
        return 0;
      }};
}

}  // namespace facestyler::cli
