// facestyler generic-head: export the generic head (OBJ with skin and eyes + the
// semantic JSON), or check another head and its semantics load.
#include "commands.h"
#include "core/error.h"
#include "head/generic_head.h"
#include "mesh/mesh_import.h"

#include <cstdio>
#include <memory>

namespace facestyler::cli {

Command addGenericHeadCommand(CLI::App& app, const GlobalOptions&) {
  auto exportDir = std::make_shared<std::string>();
  auto mesh = std::make_shared<std::string>(), semantics = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("generic-head", "Export the generic head and its semantics, or check another one");
  sub->add_option("--export", *exportDir, "Write head.obj (skin, eyes) and head.semantics.json into this directory");
  sub->add_option("--mesh", *mesh, "Check this head mesh (with --semantics)");
  sub->add_option("--semantics", *semantics, "Its semantic JSON file");
  return {sub, [exportDir, mesh, semantics] {
            const GenericHead head = mesh->empty() ? makeHumanHead() : loadGenericHead(*mesh, *semantics);
            if (!exportDir->empty()) {
              std::filesystem::create_directories(*exportDir);
              const std::filesystem::path dir(*exportDir);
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
