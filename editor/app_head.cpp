// The live head: the 3D pane (orbit, zoom, hair), the bake with its progress,
// the face map with the texels no view saw, and the offscreen renders the
// panels show (the pane, and the active view's overlay through its camera).
#include "app.h"

#include "core/error.h"
#include "gpu/context.h"
#include "gpu/upload.h"
#include "fap/synthetic_stream.h"
#include "image/resample.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>

namespace facestyler::editor {
namespace {

constexpr float kMenuHeight = 20.0f, kStatusHeight = 24.0f, kHeadWidth = 380.0f;
constexpr uint32_t kHeadTargetSide = 384;  // the pane's image: about its size on screen (the pane is 380 wide)
constexpr int kMapShown = 512;             // the face map's preview, whatever the bake's size
constexpr uint32_t kOverlaySide = 768;     // a view's overlay: this on its longer side
constexpr glm::vec4 kClear{0.16f, 0.18f, 0.22f, 1.0f};

// The face map for display: texels no view saw tinted magenta when asked.
Image8 mapPreview(const Image8& map, bool unseen) {
  Image8 shown = boxResize(map, kMapShown, kMapShown);
  for (size_t i = 0; i < shown.pixels.size(); i += 4) {
    if (unseen && shown.pixels[i + 3] < 250) {
      shown.pixels[i] = uint8_t((shown.pixels[i] + 255) / 2);
      shown.pixels[i + 1] = uint8_t(shown.pixels[i + 1] / 3);
      shown.pixels[i + 2] = uint8_t((shown.pixels[i + 2] + 255) / 2);
    }
    shown.pixels[i + 3] = 255;
  }
  return shown;
}

}  // namespace

void EditorApp::headPanel() {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(std::max(500.0f, display.x - kHeadWidth), kMenuHeight));
  ImGui::SetNextWindowSize(ImVec2(kHeadWidth, display.y - kMenuHeight - kStatusHeight));
  ImGui::Begin("Head", nullptr, kPanelFlags);
  const float side = ImGui::GetContentRegionAvail().x;
  if (headTexture_) {
    ImGui::Image(headTexture_, ImVec2(side, side));
    ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsItemHovered()) {
      if (io.MouseWheel != 0.0f) orbit_.zoom = std::clamp(orbit_.zoom * std::pow(1.1f, io.MouseWheel), 0.3f, 8.0f);
      if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        orbit_.yaw -= io.MouseDelta.x * 0.01f;
        orbit_.pitch = std::clamp(orbit_.pitch + io.MouseDelta.y * 0.01f, -1.4f, 1.4f);
      }
    }
  } else {
    ImGui::Dummy(ImVec2(side, side));
  }
  ImGui::Checkbox("hair", &showHair3d_);
  ImGui::SameLine();
  if (ImGui::Button("front")) orbit_ = OrbitCamera{};
  ImGui::SameLine();
  if (ImGui::Button("-45")) orbit_.yaw = -0.785f;
  ImGui::SameLine();
  if (ImGui::Button("+45")) orbit_.yaw = 0.785f;

  if (ImGui::Checkbox("speak", &play_)) playerStale_ = true;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::InputTextWithHint("##fap", "FAP file (empty: the built-in talking stream)", &fapPath_,
                               ImGuiInputTextFlags_EnterReturnsTrue))
    playerStale_ = true;
  if (play_ && player_) ImGui::TextDisabled("frame %zu of %zu", player_->frame(), player_->frames());

  ImGui::Separator();
  const bool busy = baking();
  if (bakes_.fullRunning()) {
    const auto [stage, fraction] = bakes_.progress();
    ImGui::ProgressBar(float(fraction), ImVec2(-1, 0), ("full bake: " + stage).c_str());
  } else if (busy) {
    ImGui::TextDisabled("re-baking the maps after the edit...");
  } else if (ImGui::Button("Bake (Ctrl+B)")) {
    startFullBake();
  }
  ImGui::TextWrapped("into %s", options_.bakeOutput.string().c_str());

  if (lastBuild_ && ImGui::CollapsingHeader("Face map")) {
    if (ImGui::Checkbox("show the texels no view saw", &showUnseen_)) mapDirty_ = true;
    if (mapDirty_ || !mapImage_) {
      const Image8 shown = mapPreview(lastBuild_->build.assets.faceMap, showUnseen_);
      if (!mapImage_) {
        mapImage_ = gpu::uploadTexture(ctx_, shown);
        mapTexture_ = ui_.addTexture(mapImage_.view());
      } else {
        ctx_.device().waitIdle();  // a frame in flight may sample the old preview
        gpu::Buffer staging(ctx_.device(), VkDeviceSize(shown.pixels.size()), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                            gpu::MemoryUsage::Upload);
        staging.write(std::as_bytes(std::span(shown.pixels)));
        ctx_.immediate([&](VkCommandBuffer cmd) {
          gpu::recordImageUpload(cmd, staging, mapImage_, gpu::state::ShaderRead, gpu::state::ShaderRead);
        });
      }
      mapDirty_ = false;
    }
    ImGui::Image(mapTexture_, ImVec2(side, side));
  }
  ImGui::End();
}

void EditorApp::recordOffscreen(VkCommandBuffer cmd, uint32_t slot) {
  if (!head_.hasGeometry()) return;
  if (!headTarget_) {
    headTarget_ = std::make_unique<OffscreenTarget>(ctx_, kHeadTargetSide, kHeadTargetSide, HeadView::kColorFormat);
    headTexture_ = ui_.addTexture(headTarget_->color().view());
  }
  if (play_ && lastBuild_ && (playerStale_ || !player_)) {
    playerStale_ = false;
    ctx_.device().waitIdle();  // the old player's frames in flight
    player_.reset();
    try {
      FapStream stream = fapPath_.empty() ? syntheticTalkStream() : readFap(fapPath_);
      for (const std::string& n : stream.notes) std::fprintf(stderr, "facestyler-editor: note: %s\n", n.c_str());
      player_ = std::make_unique<HeadPlayer>(ctx_, lastBuild_->build, std::move(stream), 2);
      lastPlayed_ = std::chrono::steady_clock::now();
    } catch (const Error& e) {
      report(e.what());
      play_ = false;
    }
  }
  if (play_ && player_) {
    const auto now = std::chrono::steady_clock::now();
    player_->advance(std::chrono::duration<double>(now - lastPlayed_).count());
    lastPlayed_ = now;
    player_->record(cmd, slot, *headTarget_, orbit_, kClear);
  } else {
    const glm::mat4 clip = orbit_.viewProj(1.0f, head_.center(), head_.radius());
    head_.render(cmd, *headTarget_, clip, kClear, false, showHair3d_);
  }

  // The active view's overlay: the head through that view's own camera.
  if (overlayBlend_ <= 0.0f || activeView_ >= photos_.size() || !photos_[activeView_].texture) return;
  const glm::vec2 size = photos_[activeView_].size;
  Overlay& o = overlays_[activeView_];
  const float scale = float(kOverlaySide) / std::max(size.x, size.y);
  const glm::uvec2 want(std::max(1u, uint32_t(std::lround(size.x * scale))),
                        std::max(1u, uint32_t(std::lround(size.y * scale))));
  if (!o.target || o.target->extent().width != want.x || o.target->extent().height != want.y) {
    ctx_.device().waitIdle();
    o.target = std::make_unique<OffscreenTarget>(ctx_, want.x, want.y, HeadView::kColorFormat);
    o.texture = ui_.addTexture(o.target->color().view());
  }
  try {
    const ViewCamera cam = cameraOf(activeView_);
    const glm::mat4 viewClip = cam.projection.depthClipFromModel(head_.center(), head_.radius() * 1.6f);
    const Look look = overlayKind_;
    if (look == Look::Weights && weightsFor_ != std::pair(bakes_.shownId(), activeView_)) {
      // The bake's views are the project's views with a photograph, in order.
      size_t bakeView = 0;
      for (size_t v = 0; v < activeView_; ++v) bakeView += doc_.project().views[v].image.has_value();
      if (lastBuild_) head_.setWeights(lastBuild_->build.shape.head.skin, lastBuild_->faceWeights, bakeView);
      weightsFor_ = {bakes_.shownId(), activeView_};
    }
    head_.render(cmd, *o.target, viewClip, glm::vec4(0.0f), true, look != Look::Weights, look,
                 glm::vec4(1.0f, 0.35f, 0.9f, 1.0f));
  } catch (const Error& e) {  // a perspective camera inside the head: no overlay
    report(e.what());
  }
}

}  // namespace facestyler::editor
