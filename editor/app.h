// The editor's panels and what they act on: the document, the selection, the
// live head and the bakes. Each frame: frame() builds the ImGui windows and
// applies the user's edits; recordOffscreen() renders the head images those
// windows show, before the frame's UI pass.
#pragma once

#include "live_bakes.h"
#include "document.h"
#include "head_player.h"
#include "head_view.h"
#include "ui_renderer.h"
#include "view_canvas.h"
#include "view_edit.h"

#include "pipeline/head_builder.h"
#include "render/offscreen_target.h"
#include "render/talking_head.h"

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace facestyler::gpu {
class Context;
class Instance;
}  // namespace facestyler::gpu

namespace facestyler::editor {

// What the user asked to open next (File > Open, File > New from photographs).
struct OpenRequest {
  std::filesystem::path project;  // open this, or with `front`: make it first (as init)
  std::filesystem::path front, left, right;
};

// The fixed panels. No window background: the frame's clear colour is it
// (software rasterizers pay for every filled pixel, and the panels cover the window).
inline constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoBackground;
// ImGui's dark style's window colour (sRGB 0.06), as the linear clear value of an sRGB swapchain.
inline constexpr float kPanelBackgroundLinear = 0.0049f;

// What a drag does to the selected points.
enum class Tool : std::uint8_t { Move, Scale, Rotate };
const char* toolName(Tool t);  // "move", "scale", "rotate"

struct AppOptions {
  uint32_t faceMapSize = kDefaultFaceMapSize, hairMapSize = kDefaultHairMapSize;  // the full bake ("Bake", outputs)
  // After each edit: a quick bake at these sizes, then the full one (not written) that refines it.
  uint32_t quickFaceMapSize = 1024, quickHairMapSize = 512, quickPhotoSize = 1024;
  uint32_t fullPhotoSize = 4096;
  std::filesystem::path bakeOutput;  // default: <project>_head beside the project
  std::string device;
};

// What the live head cost, for the benchmark: per drag event (calibration and
// upload), and from a drag's end to its new maps shown.
struct LiveTimings {
  std::vector<double> dragEventMs;
  std::vector<double> calibrateMs;
  std::vector<double> dragEndToMapsMs;            // the quick bake's maps shown
  std::vector<double> dragEndToFullMapsMs;        // the full-size maps that refine them shown
  std::vector<double> quickBakeMs, refineBakeMs;  // the bakes themselves, on the worker
  std::vector<double> dragFrameMs;  // whole frames while dragging: the event, the UI, the head drawn, presented
  // While dragging: the frame's processor time up to its submission (the event,
  // the calibration, the panels, recording), and its GPU time (timestamps).
  std::vector<double> dragCpuMs, dragGpuMs;
};

class EditorApp : private CanvasHost {
public:
  EditorApp(gpu::Context& ctx, gpu::Instance& instance, UiRenderer& ui, const GenericHead& generic, Document doc,
            AppOptions options);
  ~EditorApp();

  void frame();  // between ImGui::NewFrame and ImGui::Render
  // Before the UI pass, outside any pass; `slot`: the frame in flight.
  void recordOffscreen(VkCommandBuffer cmd, uint32_t slot);
  bool quitRequested() const { return quit_; }
  // The window's close button: asks first when there are unsaved changes.
  void closeRequested();
  std::optional<OpenRequest> takeOpenRequest() { return std::exchange(openRequest_, std::nullopt); }
  void setStatus(std::string s) { report(s); }
  void toggleHelp() { showHelp_ = !showHelp_; }
  void requestOpen(OpenRequest r) { openRequest_ = std::move(r); }
  bool animating() const { return play_; }  // frames must keep coming
  bool dragging() const { return dragView_.has_value(); }
  void recordDragFrame(double wholeMs, double cpuMs) {
    timings_.dragFrameMs.push_back(wholeMs);
    timings_.dragCpuMs.push_back(cpuMs);
  }
  void recordDragGpu(double ms) { timings_.dragGpuMs.push_back(ms); }
  void requestQuit() { quit_ = true; }

  // What the panels do, callable from a script (tests, benches).
  Document& document() override { return doc_; }
  const Document& document() const { return doc_; }
  std::vector<FdpId>& selection() override { return selection_; }
  size_t viewIndex(const std::string& name) const;  // throws for an unknown view
  // A drag of the selection by `pixels` in view `view`, as `steps` mouse events.
  void beginDrag(size_t view) override;
  void dragTo(glm::vec2 totalPixels) override;
  void endDrag() override;
  void startFullBake();
  void undo();
  void redo();
  void save();  // errors: in the status bar and on stderr; the document stays as it was
  void saveAs(const std::filesystem::path& path);
  void setTool(Tool tool) { tool_ = tool; }
  void setMirror(bool on) { mirror_ = on; }
  void showOverlay(float alpha, Look kind = Look::Textured) {
    overlayBlend_ = alpha;
    overlayKind_ = kind;
  }
  void activate(size_t view) { selectTab_ = view; }
  void play(const std::string& fap) {
    fapPath_ = fap;
    play_ = true;
    playerStale_ = true;
  }
  void orbit(float yawDegrees, float pitchDegrees) {
    orbit_.yaw = glm::radians(yawDegrees);
    orbit_.pitch = glm::radians(pitchDegrees);
  }
  bool baking() const { return bakes_.busy(); }
  bool liveMapsPending() const { return bakes_.mapsPending(); }
  const LiveTimings& timings() const { return timings_; }
  const AppOptions& options() const { return options_; }
  const std::string& status() const { return status_; }
  const std::string& lastBakeError() const { return lastBakeError_; }
  size_t fullBakesDone() const { return fullBakesDone_; }

private:
  struct Photo {
    gpu::GpuImage image;
    ImTextureID texture = nullptr;
    glm::vec2 size{1000.0f};  // pixels; a view without a photograph: a nominal square
    std::string source;       // the path it was loaded from (reloaded when the view's image changes)
  };
  struct Overlay {
    std::unique_ptr<OffscreenTarget> target;
    ImTextureID texture = nullptr;
  };

  // panels (app_panels.cpp, app_views.cpp, app_head.cpp)
  void menuBar();
  void pointsPanel();
  void viewsPanel();
  void viewCanvas(size_t view);

  // What the canvases act on (CanvasHost).
  ViewCamera viewCamera(size_t view) const override { return cameraOf(view); }
  bool pointShown(FdpId id) const override { return visible(id); }
  std::optional<size_t> draggedView() const override { return dragView_; }
  void cancelDrag() override { dragView_.reset(); }
  void viewsChanged() override { requestQuickBake(); }
  void viewAlignment(size_t view);
  void headPanel();
  void statusBar();
  void shortcuts();
  void popups();

  // state
  void syncPhotos();
  ViewCamera cameraOf(size_t view) const;
  bool visible(FdpId id) const;
  void recalibrate();
  void report(const std::string& error);  // the status bar and stderr
  void helpWindow();
  void requestQuickBake();
  void takeBakes();

  gpu::Context& ctx_;
  UiRenderer& ui_;
  const GenericHead& generic_;
  Document doc_;
  AppOptions options_;
  LiveBakes bakes_;  // its worker thread touches none of the app: joined as the app goes
  HeadView head_;
  std::vector<Photo> photos_;
  std::vector<ViewCanvas> canvases_;  // one per view
  std::vector<FdpId> selection_;
  std::string search_;
  int groupFilter_ = -1;  // index into pointGroups(), -1 all
  bool showFace_ = true, showHair_ = true, hideOthers_ = false, mirror_ = false, showHairMesh_ = true;
  Tool tool_ = Tool::Move;
  size_t activeView_ = 0;
  std::optional<size_t> selectTab_;
  std::optional<size_t> dragView_;
  glm::vec2 dragPivot_{0.0f};
  float overlayBlend_ = 0.0f;
  Look overlayKind_ = Look::Textured;  // the head over the photo: textured, silhouette, this view's weights
  std::pair<uint64_t, size_t> weightsFor_{0, size_t(-1)};  // the bake and view the weight mesh shows
  std::map<size_t, Overlay> overlays_;
  std::unique_ptr<OffscreenTarget> headTarget_;
  ImTextureID headTexture_ = nullptr;
  glm::uvec2 headSize_{0};
  OrbitCamera orbit_;
  bool showHair3d_ = true, showUnseen_ = false;
  // Speaking in the pane: a FAP file (empty: the built-in talking stream) on the last bake's head.
  bool play_ = false, playerStale_ = false;
  std::string fapPath_;
  std::unique_ptr<HeadPlayer> player_;
  std::chrono::steady_clock::time_point lastPlayed_;
  std::optional<BakedHead> lastBuild_;
  gpu::GpuImage mapImage_;
  ImTextureID mapTexture_ = nullptr;
  bool mapDirty_ = true, genericEyes_ = false;
  std::chrono::steady_clock::time_point dragEndedAt_;
  LiveTimings timings_;
  std::string status_, lastBakeError_;
  size_t fullBakesDone_ = 0;
  std::string pathInput_;
  bool openSaveAs_ = false, quit_ = false, showHelp_ = false;
  // File > Open / New: the paths typed, and what waits on "unsaved changes?".
  bool openOpen_ = false, openNew_ = false, openDiscard_ = false;
  std::string frontInput_, leftInput_, rightInput_;
  std::optional<OpenRequest> openRequest_, afterDiscard_;
  bool quitAfterDiscard_ = false;
};

}  // namespace facestyler::editor
