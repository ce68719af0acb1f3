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

Command addInitCommand(CLI::App& app, const GlobalOptions&) {
  auto request = std::make_shared<InitRequest>();
  auto left = std::make_shared<std::string>(), right = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("init", "Create a project from photographs, placing the FDPs automatically");
  sub->add_option("photo", request->front, "Front photograph (one face, looking at the camera)")->required();
  sub->add_option("--left", *left, "Photograph of the person's left side");
  sub->add_option("--right", *right, "Photograph of the person's right side");
  sub->add_option("-o,--output", request->output, "Project file to write (.fsp)")->required();
  auto face = std::make_shared<int>(0);
  auto focal = std::make_shared<float>(0.0f);
  auto noMask = std::make_shared<bool>(false);
  sub->add_option("--face", *face, "In a group photo, which face (numbered left to right from 1; default: the largest)")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--focal", *focal,
                  "Focal length of the front camera, 35 mm equivalent, in mm (default: the photo's EXIF)")
      ->check(CLI::Range(1.0f, 5000.0f));
  sub->add_flag("--orthographic", request->orthographic,
                "Treat the photographs as orthographic (ignore EXIF focal length)");
  sub->add_flag("--no-mask", *noMask, "Do not segment the photographs (every pixel may reach the maps)");
  return {sub, [request, left, right, face, focal, noMask] {
            if (*face > 0) request->face = *face;
            if (*focal > 0.0f) request->focal35mm = *focal;
            request->segment = !*noMask;
            if (!left->empty()) request->left = *left;
            if (!right->empty()) request->right = *right;
            preloadLandmarkModel();  // while the generic head loads
            printInitReport(initProject(makeHumanHead(), *request));
            return 0;
          }};
}

Command addBakeCommand(CLI::App& app, const GlobalOptions& global) {
  auto request = std::make_shared<BakeRequest>();
  auto json = std::make_shared<bool>(false);
  auto noPreview = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand("bake", "Calibrate the head and bake face map, hair, iris and eyeball");
  sub->add_option("project", request->project, "Project file (.fsp)")->required();
  auto output = std::make_shared<std::filesystem::path>();
  sub->add_option("-o,--output", *output, "Output directory")->required();
  sub->add_option("--size", request->options.faceMapSize, "Face map size (square)")->check(CLI::Range(64, 4096));
  sub->add_option("--hair-size", request->options.hairMapSize, "Hair map size (square)")->check(CLI::Range(64, 4096));
  sub->add_flag("--no-preview", *noPreview, "Skip the preview renders");
  sub->add_flag("--json", *json, "Print a machine-readable summary on stdout");
  return {sub, [&global, request, output, json, noPreview] {
            request->options.previews = !*noPreview;
            request->output = *output;
            auto generic = std::async(std::launch::async, [] { return makeHumanHead(); });  // while Vulkan starts
            gpu::Context ctx(contextOptions(global));
            const nlohmann::json summary = bakeProject(ctx, generic.get(), *request);
            if (*json) {
              std::cout << summary.dump(2) << "\n";
            } else {
              std::printf("baked %s into %s on %s: %zu files, %.0f ms\n", request->project.string().c_str(),
                          output->string().c_str(), ctx.device().info().properties.deviceName, summary["files"].size(),
                          summary["timings_ms"]["total"].get<double>());
            }
            return validationExit(ctx);
          }};
}

}  // namespace facestyler::cli
