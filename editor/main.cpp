// facestyler-editor: the Face Styler application (thesis chapters 3-4). Opens
// a project, or makes one from photographs as `facestyler init` does; shows
// every view's photograph with its feature points and hair, lets the user
// select, drag, scale, rotate and mirror them, align each photo, and shows the
// calibrated head updating live while a point moves; bakes exactly as
// `facestyler bake`. GLFW + Vulkan (the window programs' shell, facestyler_window), Dear ImGui
// (Debian's libimgui-dev: its GLFW input backend, our renderer).
#include "cli_help.h"
#include "app.h"
#include "script.h"
#include "core/statistics.h"
#include "ui_renderer.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/program.h"
#include "gpu/command_pool.h"
#include "gpu/context.h"
#include "gpu/query_pool.h"
#include "gpu/render_pass.h"
#include "head/head_cache.h"
#include "landmarks/face_landmarks.h"
#include "pipeline/project_init.h"
#include "shell.h"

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

Program program("facestyler-editor");
void note(const std::string& n) { program.note(n); }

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

// Dear ImGui's context and its GLFW input backend, for the window's lifetime.
class ImGuiSession {
public:
  explicit ImGuiSession(viewer::Window& window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; nothing to remember
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForVulkan(window.handle(), true);
  }
  ~ImGuiSession() {
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;
};

// Per frame in flight: two timestamps round the frame's GPU work while a
// point is dragged, read when the slot comes round again.
class DragStamps {
public:
  explicit DragStamps(const gpu::Device& device) {
    for (uint32_t i = 0; i < viewer::Presenter::kInFlight; ++i) stamps_.emplace_back(device, 2);
  }
  void begin(VkCommandBuffer cmd, uint32_t slot, EditorApp& app) {
    if (stamped_[slot]) {
      if (const auto ms = stamps_[slot].elapsedMs(0, 1)) app.recordDragGpu(*ms);
      stamped_[slot] = false;
    }
    stamps_[slot].reset(cmd);
    stamps_[slot].write(cmd, 0, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
  }
  void end(VkCommandBuffer cmd, uint32_t slot, bool dragging) {
    stamps_[slot].write(cmd, 1, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT);
    stamped_[slot] = dragging;
  }

private:
  std::vector<gpu::TimestampPool> stamps_;
  std::vector<bool> stamped_ = std::vector<bool>(viewer::Presenter::kInFlight, false);
};

double msSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// The editor's windows, one after another (File > Open replaces the app), and
// the script that drives them in tests and benchmarks.
class EditorLoop {
public:
  EditorLoop(const Options& options, viewer::WindowShell& shell, UiRenderer& ui, const GenericHead& head,
             const std::vector<ScriptCommand>& script)
      : options_(options), shell_(shell), ui_(ui), head_(head), runner_(script), stamps_(shell.context().device()) {
    const OpenRequest first{options.front.empty() ? options.project : options.output, options.front, options.left,
                            options.right};
    editor_ =
        std::make_unique<EditorApp>(shell.context(), shell.instance(), ui, head, openOrInit(first, head), options.app);
  }

  int run() {
    for (long frame = 0; !editor_->quitRequested() && (options_.frames == 0 || frame < options_.frames); ++frame) {
      step();
      openNext();
    }
    shell_.waitIdle();
    return report();
  }

private:
  // Input, the script's step, the UI, and the frame drawn and presented.
  void step() {
    EditorApp& app = *editor_;
    viewer::Window& window = shell_.window();
    const auto frameStart = std::chrono::steady_clock::now();
    if (window.shouldClose()) {  // the close button: asks first about unsaved changes
      window.cancelClose();
      app.closeRequested();
    }
    // Idle, the editor sleeps until the user acts: a bake in the background
    // gets the processor (woken each 30 ms to show its progress).
    if (runner_.idle() && !app.animating()) window.waitEvents(app.baking() || app.liveMapsPending() ? 0.03 : 0.25);
    else
      window.poll();
    shell_.presenter().followWindow();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const std::string shot = runner_.step(app);
    const bool dragging = app.dragging();
    app.frame();
    ImGui::Render();

    double cpuMs = 0.0;
    const bool drawn = shell_.frame([&](viewer::ShellFrame& f) {
      stamps_.begin(f.cmd, f.slot, app);
      app.recordOffscreen(f.cmd, f.slot);
      gpu::beginPass(f.cmd, f.extent, f.color, {}, glm::vec4(glm::vec3(kPanelBackgroundLinear), 1.0f));
      ui_.record(f.cmd, *ImGui::GetDrawData(), f.slot);
      vkCmdEndRendering(f.cmd);
      stamps_.end(f.cmd, f.slot, dragging);
      f.screenshot = shot;
      cpuMs = msSince(frameStart);
    });
    if (drawn && dragging) app.recordDragFrame(msSince(frameStart), cpuMs);
  }

  // A project the user asked to open replaces the app once it stands.
  void openNext() {
    std::optional<OpenRequest> next = editor_->takeOpenRequest();
    if (!next) return;
    try {
      Document doc = openOrInit(*next, head_);
      shell_.presenter().frames().waitAll();
      AppOptions appOptions = options_.app;
      appOptions.bakeOutput.clear();  // beside the new project
      auto opened =
          std::make_unique<EditorApp>(shell_.context(), shell_.instance(), ui_, head_, std::move(doc), appOptions);
      editor_ = std::move(opened);  // the old one (and its bake thread) goes once the new one stands
    } catch (const Error& e) {
      editor_->setStatus(e.what());
    }
  }

  int report() const {
    const EditorApp& app = *editor_;
    std::printf("project: %s\n", app.document().path().string().c_str());
    if (!app.status().empty()) std::printf("status: %s\n", app.status().c_str());
    if (!options_.benchJson.empty()) writeBench(options_.benchJson, app, shell_.context());
    const LiveTimings& t = app.timings();
    if (!t.dragEventMs.empty())
      std::printf(
          "live head: %zu drag events, median %.1f ms (calibration %.1f ms); frames while dragging: %.1f ms to "
          "submit + %.1f ms on the GPU, %.1f ms presented; drag end to new maps %.0f ms, to full-size maps %.0f ms\n",
          t.dragEventMs.size(), median(t.dragEventMs), median(t.calibrateMs), median(t.dragCpuMs), median(t.dragGpuMs),
          median(t.dragFrameMs), median(t.dragEndToMapsMs), median(t.dragEndToFullMapsMs));
    if (!runner_.done()) {
      std::fprintf(stderr, "facestyler-editor: the window closed before the script finished\n");
      return 1;
    }
    return 0;
  }

  const Options& options_;
  viewer::WindowShell& shell_;
  UiRenderer& ui_;
  const GenericHead& head_;
  ScriptRunner runner_;
  DragStamps stamps_;
  std::unique_ptr<EditorApp> editor_;
};

int run(const Options& options) {
  std::future<GenericHead> generic =
      std::async(std::launch::async, [] { return loadMakeHumanHeadCached(kMakeHumanPath, program.cacheNote()); });
  if (!options.front.empty()) preloadLandmarkModel();
  const std::vector<ScriptCommand> script = parseScript(options.script);  // errors before any window opens

  viewer::WindowShell shell({.width = options.width,
                             .height = options.height,
                             .device = options.app.device,
                             .validation = options.validation,
                             .note = program.cacheNote()});
  const ImGuiSession imgui(shell.window());
  UiRenderer ui(shell.context(), shell.swapchain().format(), viewer::Presenter::kInFlight);
  const GenericHead head = generic.get();
  const int rc = EditorLoop(options, shell, ui, head, script).run();
  return rc ? rc : shell.context().validationLog().exitCode();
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
  facestyler::cli::addVersionFlag(app, "facestyler-editor");
  app.footer(
      "Examples:\n"
      "  facestyler-editor --front me.jpg -o me/me.fsp\n"
      "  facestyler-editor me/me.fsp --bake-output me/head");
  if (const auto exit = facestyler::cli::parseOrExit(app, argc, argv)) return *exit;
  if (o.project.empty() == o.front.empty())
    throw facestyler::Error(facestyler::ErrorKind::InvalidInput,
                            "give a project to open, or --front PHOTO -o NEW.fsp to start one");
  if (!o.front.empty() && o.output.empty())
    throw facestyler::Error(facestyler::ErrorKind::InvalidInput, "--front needs -o NEW.fsp (where the project goes)");
  return facestyler::editor::run(o);
}

}  // namespace

int main(int argc, char** argv) {
  return facestyler::editor::program.run([&] { return runMain(argc, argv); });
}
