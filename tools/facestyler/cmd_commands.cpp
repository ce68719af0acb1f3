// Registration of init, bake and demo.
#include "commands.h"
#include "core/cache_dir.h"
#include "core/program.h"
#include "core/error.h"
#include "core/quote.h"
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

std::string viewerCommand() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (const std::filesystem::path& p : {exe.parent_path() / "facestyler-viewer",  // installed: bin/
                                           exe.parent_path().parent_path() / "viewer" / "facestyler-viewer"})  // build/
      if (std::filesystem::exists(p, ec)) return p.string();
  }
  return "facestyler-viewer";
}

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

void addInitOptions(CLI::App* sub, InitArgs& a) {
  sub->add_option("--left", a.left, "Photograph of the person's left side");
  sub->add_option("--right", a.right, "Photograph of the person's right side");
  sub->add_option("--face", a.face,
                  "In a group photo, which face (numbered left to right from 1; default: the largest)")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--focal", a.focal,
                  "Focal length of the front camera, 35 mm equivalent, in mm (default: the photo's EXIF)")
      ->check(CLI::Range(1.0f, 5000.0f));
  sub->add_flag("--orthographic", a.request.orthographic,
                "Treat the photographs as orthographic (ignore EXIF focal length)");
  sub->add_flag("--no-mask", a.noMask, "Do not segment the photographs (every pixel may reach the maps)");
}

InitRequest initRequest(const InitArgs& a) {
  InitRequest request = a.request;
  if (a.face > 0) request.face = a.face;
  if (a.focal > 0.0f) request.focal35mm = a.focal;
  request.segment = !a.noMask;
  if (!a.left.empty()) request.left = a.left;
  if (!a.right.empty()) request.right = a.right;
  return request;
}

Command addInitCommand(CLI::App& app, const GlobalOptions&) {
  auto a = std::make_shared<InitArgs>();
  CLI::App* sub = app.add_subcommand("init", "Create a project from photographs, placing the FDPs automatically");
  sub->add_option("photo", a->request.front, "Front photograph (one face, looking at the camera)")->required();
  sub->add_option("-o,--output", a->request.output, "Project file to write (.fsp)")->required();
  addInitOptions(sub, *a);
  sub->footer(
      "Examples:\n"
      "  facestyler init me.jpg -o me/me.fsp\n"
      "  facestyler init front.jpg --left left.jpg --right right.jpg -o me/me.fsp && facestyler bake me/me.fsp -o "
      "me/head");
  return {sub, [a] {
            preloadLandmarkModel();  // while the generic head loads
            printInitReport(initProject(makeHumanHead(), initRequest(*a)));
            return 0;
          }};
}

struct BakeArgs {
  BakeRequest request;
  std::filesystem::path output;
  bool json = false, noPreview = false;
};

void addBakeOptions(CLI::App* sub, BakeArgs& a) {
  sub->add_option("--size", a.request.options.faceMapSize, "Face map size (square)")->check(CLI::Range(64, 4096));
  sub->add_option("--hair-size", a.request.options.hairMapSize, "Hair map size (square)")->check(CLI::Range(64, 4096));
  sub->add_flag("--no-preview", a.noPreview, "Skip the preview renders");
  sub->add_flag("--json", a.json, "Print a machine-readable summary on stdout");
}

void printBakeSummary(const BakeArgs& a, const nlohmann::json& summary, gpu::Context& ctx) {
  if (a.json) {
    std::cout << summary.dump(2) << "\n";
    return;
  }
  std::printf("baked %s into %s on %s: %zu files, %.0f ms\n", summary["project"].get<std::string>().c_str(),
              summary["output"].get<std::string>().c_str(), ctx.device().info().properties.deviceName,
              summary["files"].size(), summary["timings_ms"]["total"].get<double>());
}

Command addBakeCommand(CLI::App& app, const GlobalOptions& global) {
  auto a = std::make_shared<BakeArgs>();
  CLI::App* sub = app.add_subcommand("bake", "Calibrate the head and bake face map, hair, iris and eyeball");
  sub->add_option("project", a->request.project, "Project file (.fsp)")->required();
  sub->add_option("-o,--output", a->output, "Output directory")->required();
  addBakeOptions(sub, *a);
  sub->footer(
      "Examples:\n"
      "  facestyler bake me/me.fsp -o me/head\n"
      "  facestyler bake me/me.fsp -o me/head --size 1024 --json");
  return {sub, [&global, a] {
            a->request.options.previews = !a->noPreview;
            a->request.output = a->output;
            auto generic = std::async(std::launch::async, [] { return makeHumanHead(); });  // while Vulkan starts
            gpu::Context ctx(contextOptions(global));
            printBakeSummary(*a, bakeProject(ctx, generic.get(), a->request), ctx);
            return validationExit(ctx);
          }};
}

// An -o for make: absent, empty, or a folder make wrote (project/ and head/, nothing else).
void checkMakeOutput(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec))
    throw Error(ErrorKind::InvalidInput, dir.string() + ": exists and is not a folder (make writes a folder)");
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name != "project" && name != "head")
      throw Error(ErrorKind::InvalidInput, dir.string() + ": exists and is not a head or project folder (it holds " +
                                               quoteInput(name) +
                                               "; make writes only project/ and head/ there): choose another -o");
  }
}

struct MakeArgs {
  InitArgs init;
  BakeArgs bake;
};

Command addMakeCommand(CLI::App& app, const GlobalOptions& global) {
  auto a = std::make_shared<MakeArgs>();
  CLI::App* sub = app.add_subcommand("make", "Photograph to head in one step: init, then bake (DIR/project, DIR/head)");
  sub->add_option("photo", a->init.request.front, "Front photograph (one face, looking at the camera)")->required();
  sub->add_option("-o,--output", a->bake.output, "Folder to write: DIR/project/ and DIR/head/")->required();
  addInitOptions(sub, a->init);
  addBakeOptions(sub, a->bake);
  sub->footer(
      "Examples:\n"
      "  facestyler make me.jpg -o me\n"
      "  facestyler make front.jpg --left left.jpg --right right.jpg -o me --size 1024");
  return {
      sub, [&global, a] {
        checkMakeOutput(a->bake.output);
        a->bake.request.options.previews = !a->bake.noPreview;
        preloadLandmarkModel();  // while the generic head loads
        const GenericHead generic = makeHumanHead();
        gpu::Context ctx(contextOptions(global));
        const nlohmann::json summary =
            makeHead(ctx, generic, a->bake.output, initRequest(a->init), a->bake.request, !a->bake.json);
        printBakeSummary(a->bake, summary, ctx);
        if (!a->bake.json) {
          const std::filesystem::path head = a->bake.output / "head";
          std::printf("look at %s/preview_front.png and %s/preview_three_quarter.png\n", head.string().c_str(),
                      head.string().c_str());
          std::printf("make it speak: facestyler say \"Hello there\" --head %s -o hello.mp4\n", head.string().c_str());
          std::printf("watch it: %s --head %s --environment photo\n", viewerCommand().c_str(), head.string().c_str());
        }
        return validationExit(ctx);
      }};
}

}  // namespace facestyler::cli
