// Registration of init, bake and demo.
#include "commands.h"
#include "core/cache_dir.h"
#include "core/program.h"
#include "core/error.h"
#include "gpu/context.h"
#include "head/generic_head.h"
#include "head/head_cache.h"
#include "landmarks/face_landmarks.h"
#include "reconstruct.h"

#include <cstdio>
#include <future>
#include <iostream>
#include <memory>

namespace facestyler::cli {

gpu::ContextOptions contextOptions(const GlobalOptions& g) {
  gpu::ContextOptions o;
  o.instance = gpu::instanceOptionsFromEnvironment({g.validation, false, {}});
  o.device = g.device;
  o.note = cacheNote;
  return o;
}

Program& program() {
  static Program p("facestyler");
  return p;
}

void printNote(const std::string& note) { program().note(note); }

void cacheNote(const std::string& note) { program().cacheNote()(note); }

GenericHead makeHumanHead() { return loadMakeHumanHeadCached(kMakeHumanPath, cacheNote); }

int validationExit(gpu::Context& ctx) {
  for (const std::string& m : ctx.validationLog().messages()) std::fprintf(stderr, "[validation] %s\n", m.c_str());
  return ctx.validationLog().exitCode();
}

// Each command's options in one struct, shared by its registration and its run.
struct InitArgs {
  InitRequest request;
  std::string left, right;
  int face = 0;
  float focal = 0.0f;
  bool noMask = false;
};

Command addInitCommand(CLI::App& app, const GlobalOptions&) {
  auto a = std::make_shared<InitArgs>();
  CLI::App* sub = app.add_subcommand("init", "Create a project from photographs, placing the FDPs automatically");
  sub->add_option("photo", a->request.front, "Front photograph (one face, looking at the camera)")->required();
  sub->add_option("--left", a->left, "Photograph of the person's left side");
  sub->add_option("--right", a->right, "Photograph of the person's right side");
  sub->add_option("-o,--output", a->request.output, "Project file to write (.fsp)")->required();
  sub->add_option("--face", a->face,
                  "In a group photo, which face (numbered left to right from 1; default: the largest)")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--focal", a->focal,
                  "Focal length of the front camera, 35 mm equivalent, in mm (default: the photo's EXIF)")
      ->check(CLI::Range(1.0f, 5000.0f));
  sub->add_flag("--orthographic", a->request.orthographic,
                "Treat the photographs as orthographic (ignore EXIF focal length)");
  sub->add_flag("--no-mask", a->noMask, "Do not segment the photographs (every pixel may reach the maps)");
  return {sub, [a] {
            InitRequest& request = a->request;
            if (a->face > 0) request.face = a->face;
            if (a->focal > 0.0f) request.focal35mm = a->focal;
            request.segment = !a->noMask;
            if (!a->left.empty()) request.left = a->left;
            if (!a->right.empty()) request.right = a->right;
            preloadLandmarkModel();  // while the generic head loads
            printInitReport(initProject(makeHumanHead(), request));
            return 0;
          }};
}

struct BakeArgs {
  BakeRequest request;
  std::filesystem::path output;
  bool json = false, noPreview = false;
};

Command addBakeCommand(CLI::App& app, const GlobalOptions& global) {
  auto a = std::make_shared<BakeArgs>();
  CLI::App* sub = app.add_subcommand("bake", "Calibrate the head and bake face map, hair, iris and eyeball");
  sub->add_option("project", a->request.project, "Project file (.fsp)")->required();
  sub->add_option("-o,--output", a->output, "Output directory")->required();
  sub->add_option("--size", a->request.options.faceMapSize, "Face map size (square)")->check(CLI::Range(64, 4096));
  sub->add_option("--hair-size", a->request.options.hairMapSize, "Hair map size (square)")->check(CLI::Range(64, 4096));
  sub->add_flag("--no-preview", a->noPreview, "Skip the preview renders");
  sub->add_flag("--json", a->json, "Print a machine-readable summary on stdout");
  return {sub, [&global, a] {
            a->request.options.previews = !a->noPreview;
            a->request.output = a->output;
            auto generic = std::async(std::launch::async, [] { return makeHumanHead(); });  // while Vulkan starts
            gpu::Context ctx(contextOptions(global));
            const nlohmann::json summary = bakeProject(ctx, generic.get(), a->request);
            if (a->json) {
              std::cout << summary.dump(2) << "\n";
            } else {
              std::printf("baked %s into %s on %s: %zu files, %.0f ms\n", a->request.project.string().c_str(),
                          a->output.string().c_str(), ctx.device().info().properties.deviceName,
                          summary["files"].size(), summary["timings_ms"]["total"].get<double>());
            }
            return validationExit(ctx);
          }};
}

}  // namespace facestyler::cli
