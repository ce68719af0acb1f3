// facestyler-editor: the Face Styler application (thesis chapters 3-4). Opens
// a project, or makes one from photographs as `facestyler init` does; shows
// every view's photograph with its feature points and hair, lets the user
// select, drag, scale, rotate and mirror them, align each photo, and shows the
// calibrated head updating live while a point moves; bakes exactly as
// `facestyler bake`. GLFW + Vulkan (the viewer's window code), Dear ImGui
// (Debian's libimgui-dev: its GLFW input backend, our renderer).
#include "app.h"
#include "script.h"
#include "core/statistics.h"
#include "ui_renderer.h"

#include "core/atomic_file.h"
#include "core/cache_dir.h"
#include "core/error.h"
#include "core/filesystem_error.h"
#include "gpu/command_pool.h"
#include "gpu/context.h"
#include "gpu/query_pool.h"
#include "gpu/readback.h"
#include "gpu/render_pass.h"
#include "head/head_cache.h"
#include "image/image_io.h"
#include "landmarks/face_landmarks.h"
#include "pipeline/project_init.h"
#include "presenter.h"
#include "surface.h"
#include "window.h"

#include <CLI/CLI.hpp>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <future>

namespace facestyler::editor {
namespace {

struct Options {
  std::string project;
  std::string front, left, right;  // --front: a new project from photographs (init)
  std::string output;              // its .fsp
  int width = 1600, height = 900;
  long frames = 0;  // 0: until closed
  std::string script;
  std::string benchJson;
  bool validation = false;
  AppOptions app;
};

void note(const std::string& n) { std::fprintf(stderr, "facestyler-editor: note: %s\n", n.c_str()); }
CacheNotes cacheNotes;  // said once, after a run that succeeded

void writeBench(const std::string& path, const EditorApp& app, const gpu::Context& ctx) {
  const LiveTimings& t = app.timings();
  nlohmann::json j;
  j["device"] = ctx.device().info().properties.deviceName;
  j["drag_events"] = t.dragEventMs.size();
  j["drag_event_ms"] = {{"median", median(t.dragEventMs)}, {"p95", percentile(t.dragEventMs, 0.95)}};
  j["calibrate_ms"] = {{"median", median(t.calibrateMs)}};
  j["drag_frame_ms"] = {{"median", median(t.dragFrameMs)}, {"p95", percentile(t.dragFrameMs, 0.95)}};
  j["drag_frame_cpu_ms"] = {{"median", median(t.dragCpuMs)}, {"p95", percentile(t.dragCpuMs, 0.95)}};
  j["drag_frame_gpu_ms"] = {{"median", median(t.dragGpuMs)}, {"p95", percentile(t.dragGpuMs, 0.95)}};
  j["drag_end_to_maps_ms"] = {{"median", median(t.dragEndToMapsMs)}, {"all", t.dragEndToMapsMs}};
  j["quick_bake_ms"] = {{"median", median(t.quickBakeMs)}, {"size", app.options().quickFaceMapSize}};
  j["full_bake_ms"] = {{"median", median(t.refineBakeMs)}, {"size", app.options().faceMapSize}};
  j["drag_end_to_full_maps_ms"] = {{"median", median(t.dragEndToFullMapsMs)}, {"all", t.dragEndToFullMapsMs}};
  writeFileAtomically(path, j.dump(2) + "\n");
}

Document openOrInit(const OpenRequest& o, const GenericHead& generic) {
  if (o.front.empty()) return Document::open(o.project);
  InitRequest request;
  request.front = o.front;
  if (!o.left.empty()) request.left = o.left;
  if (!o.right.empty()) request.right = o.right;
  request.output = o.project;
  const InitReport report = initProject(generic, request);
  for (const std::string& l : report.lines) std::printf("%s\n", l.c_str());
  for (const std::string& w : report.warnings) note(w);
  return Document::open(o.project);
}

int run(const Options& options) {
  std::future<GenericHead> generic =
      std::async(std::launch::async, [] { return loadMakeHumanHeadCached(kMakeHumanPath, cacheNotes.collector()); });
  if (!options.front.empty()) preloadLandmarkModel();
  const std::vector<ScriptCommand> script = parseScript(options.script);  // errors before any window opens

  viewer::Window window(options.width, options.height, "Face Styler");
  gpu::Instance instance(
      gpu::instanceOptionsFromEnvironment({options.validation, false, viewer::Window::requiredInstanceExtensions()}));
  const viewer::Surface surface(instance.get(), window);
  gpu::ContextOptions ctxOptions;
  ctxOptions.device = options.app.device;
  ctxOptions.deviceExtensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
  ctxOptions.presentTo = surface.get();
  ctxOptions.note = cacheNotes.collector();
  gpu::Context ctx(instance, ctxOptions);
  ctx.validationLog().setEcho(true);
  viewer::Presenter presenter(ctx, surface.get(), window);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; nothing to remember
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForVulkan(window.handle(), true);
  int rc = 0;
  {
    UiRenderer ui(ctx, presenter.swapchain().format(), viewer::Presenter::kInFlight);
    const GenericHead head = generic.get();
    const OpenRequest first{options.front.empty() ? options.project : options.output, options.front, options.left,
                            options.right};
    auto editor = std::make_unique<EditorApp>(ctx, instance, ui, head, openOrInit(first, head), options.app);
    ScriptRunner runner(script);
    // Per frame in flight: two timestamps round the frame's GPU work, read when the slot comes round again.
    std::vector<gpu::TimestampPool> stamps;
    std::vector<bool> stampedDrag(viewer::Presenter::kInFlight, false);
    for (uint32_t i = 0; i < viewer::Presenter::kInFlight; ++i) stamps.emplace_back(ctx.device(), 2);
    for (long frame = 0; !editor->quitRequested() && (options.frames == 0 || frame < options.frames); ++frame) {
      EditorApp& app = *editor;
      const auto frameStart = std::chrono::steady_clock::now();
      if (window.shouldClose()) {  // the close button: asks first about unsaved changes
        window.cancelClose();
        app.closeRequested();
      }
      // Idle, the editor sleeps until the user acts: a bake in the background
      // gets the processor (woken each 30 ms to show its progress).
      if (runner.idle() && !app.animating()) window.waitEvents(app.baking() || app.liveMapsPending() ? 0.03 : 0.25);
      else
        window.poll();
      presenter.followWindow();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      const std::string shot = runner.step(app);
      const bool dragging = app.dragging();
      app.frame();
      ImGui::Render();

      VkCommandBuffer cmd = presenter.frames().begin();
      const uint32_t slot = presenter.frames().slot();
      if (stampedDrag[slot]) {
        if (const auto ms = stamps[slot].elapsedMs(0, 1)) app.recordDragGpu(*ms);
        stampedDrag[slot] = false;
      }
      stamps[slot].reset(cmd);
      stamps[slot].write(cmd, 0, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
      const VkSemaphore available = presenter.imageAvailable()[slot].get();
      viewer::Swapchain& swapchain = presenter.swapchain();
      const std::optional<uint32_t> image = swapchain.acquire(available);
      if (!image) {
        gpu::end(cmd);
        presenter.recreate();
        continue;
      }
      app.recordOffscreen(cmd, slot);
      gpu::ImageState colorState = gpu::state::Undefined;
      beginPass(cmd, swapchain.extent(), {swapchain.image(*image), swapchain.view(*image), &colorState}, {},
                glm::vec4(glm::vec3(kPanelBackgroundLinear), 1.0f));
      ui.record(cmd, *ImGui::GetDrawData(), slot);
      vkCmdEndRendering(cmd);
      const gpu::ReadbackImage presented(swapchain.image(*image), VK_IMAGE_ASPECT_COLOR_BIT, swapchain.extent().width,
                                         swapchain.extent().height, swapchain.format());
      std::optional<gpu::Buffer> readback;
      if (!shot.empty()) {
        readback = gpu::createReadbackBuffer(ctx.device(), presented);
        gpu::recordReadback(cmd, presented, colorState, *readback);
      }
      gpu::imageBarrier(cmd, swapchain.image(*image), VK_IMAGE_ASPECT_COLOR_BIT, colorState, gpu::state::Present);
      stamps[slot].write(cmd, 1, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT);
      stampedDrag[slot] = dragging;
      const double cpuMs =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frameStart).count();
      presenter.frames().submit(available, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                swapchain.renderFinished(*image));
      if (readback) {
        presenter.frames().waitAll();
        saveImage(shot, gpu::unpackImage8(*readback, presented));
        std::printf("screenshot: %s\n", shot.c_str());
      }
      if (!swapchain.present(*image)) presenter.recreate();
      if (dragging)
        app.recordDragFrame(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frameStart).count(), cpuMs);
      if (std::optional<OpenRequest> next = app.takeOpenRequest()) {
        try {
          Document doc = openOrInit(*next, head);
          presenter.frames().waitAll();
          AppOptions appOptions = options.app;
          appOptions.bakeOutput.clear();  // beside the new project
          auto opened = std::make_unique<EditorApp>(ctx, instance, ui, head, std::move(doc), appOptions);
          editor = std::move(opened);  // the old one (and its bake thread) goes once the new one stands
        } catch (const Error& e) {
          app.setStatus(e.what());
        }
      }
    }
    EditorApp& app = *editor;
    presenter.frames().waitAll();
    ctx.device().waitIdle();
    if (!runner.done()) {
      std::fprintf(stderr, "facestyler-editor: the window closed before the script finished\n");
      rc = 1;
    }
    std::printf("project: %s\n", app.document().path().string().c_str());
    if (!app.status().empty()) std::printf("status: %s\n", app.status().c_str());
    if (!options.benchJson.empty()) writeBench(options.benchJson, app, ctx);
    const LiveTimings& t = app.timings();
    if (!t.dragEventMs.empty())
      std::printf(
          "live head: %zu drag events, median %.1f ms (calibration %.1f ms); frames while dragging: %.1f ms to "
          "submit + %.1f ms on the GPU, %.1f ms presented; drag end to new maps %.0f ms, to full-size maps %.0f ms\n",
          t.dragEventMs.size(), median(t.dragEventMs), median(t.calibrateMs), median(t.dragCpuMs), median(t.dragGpuMs),
          median(t.dragFrameMs), median(t.dragEndToMapsMs), median(t.dragEndToFullMapsMs));
  }
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  return rc ? rc : ctx.validationLog().exitCode();
}

}  // namespace
}  // namespace facestyler::editor

namespace {

int runMain(int argc, char** argv) {
  facestyler::editor::Options o;
  CLI::App app{"Face Styler editor: views, feature points and hair, with the head updating live"};
  app.add_option("project", o.project, "Project to open (.fsp)");
  app.add_option("--front", o.front, "Start a new project from this front photograph (as facestyler init)");
  app.add_option("--left", o.left, "... with this left view");
  app.add_option("--right", o.right, "... and this right view");
  app.add_option("-o,--output", o.output, "The new project's file (.fsp), with --front");
  app.add_option("--bake-output", o.app.bakeOutput, "Where Bake writes the head (default: <project>_head)");
  app.add_option("--size", o.app.faceMapSize, "Face map size of a full bake")->check(CLI::Range(64, 4096));
  app.add_option("--hair-size", o.app.hairMapSize, "Hair map size of a full bake")->check(CLI::Range(64, 4096));
  app.add_option("--live-size", o.app.quickFaceMapSize, "Face map size re-baked after each edit")
      ->check(CLI::Range(64, 4096));
  app.add_option("--width", o.width, "Window width")->check(CLI::Range(640, 16384));
  app.add_option("--height", o.height, "Window height")->check(CLI::Range(480, 16384));
  app.add_option("--frames", o.frames, "Quit after this many frames (testing)");
  app.add_option("--script", o.script,
                 "Run these editor actions, one step a frame (testing, benchmarks; see script.h)");
  app.add_option("--bench-json", o.benchJson, "Write the live head's timings here");
  app.add_option("--device", o.app.device, "Vulkan device: index or part of its name");
  app.add_flag("--validate", o.validation, "Enable the Vulkan validation layer");
  CLI11_PARSE(app, argc, argv);
  try {
    if (o.project.empty() == o.front.empty())
      throw facestyler::Error(facestyler::ErrorKind::InvalidInput,
                              "give a project to open, or --front PHOTO -o NEW.fsp to start one");
    if (!o.front.empty() && o.output.empty())
      throw facestyler::Error(facestyler::ErrorKind::InvalidInput, "--front needs -o NEW.fsp (where the project goes)");
    const int rc = facestyler::editor::run(o);
    if (const auto n = facestyler::editor::cacheNotes.summary(); n && rc == 0) facestyler::editor::note(*n);
    return rc;
  } catch (const facestyler::Error& e) {
    std::fprintf(stderr, "facestyler-editor: %s\n", e.what());
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return runMain(argc, argv);
  } catch (const std::filesystem::filesystem_error& e) {
    std::fprintf(stderr, "facestyler-editor: %s\n", facestyler::fileSystemError(e).what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "facestyler-editor: unexpected error: %s\n", e.what());
    return 1;
  } catch (...) {
    std::fprintf(stderr, "facestyler-editor: unexpected error\n");
    return 1;
  }
}
