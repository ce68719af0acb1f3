// The editor's head: the calibrated skin, hair and eyes with their baked
// maps, drawn with the engine's textured mesh pipeline into offscreen images
// the panels show (the 3D pane, and each view's overlay through that view's
// own camera). While a point is dragged only the geometry changes (the maps
// follow through their texture coordinates); a bake replaces the maps. Both
// replace GPU objects after the device is idle (gpu/device.h's one policy).
#pragma once

#include "gpu/gpu_image.h"
#include "gpu/gpu_mesh.h"
#include "gpu/sampler.h"
#include "bake/view_weights.h"
#include "render/head_assets.h"
#include "render/mesh_pipeline.h"
#include "render/offscreen_target.h"

#include <memory>
#include <optional>

namespace facestyler::gpu {
class Context;
}

namespace facestyler::editor {

enum class Look {
  Textured,    // the maps, lit
  Silhouette,  // one flat colour
  Weights,     // the skin coloured by one view's weight (setWeights): dark blue 0 to yellow (enough to count as seen)
};

class HeadView {
public:
  static constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_SRGB;
  explicit HeadView(gpu::Context& ctx);

  // New skin, hair and eye meshes (a drag, a calibration).
  void setGeometry(const HeadAssets& assets);
  // New face, hair and eye maps (a bake); images of the same size are reused.
  void setMaps(const HeadAssets& assets);
  // The skin of a bake with `weights` of its view `view` (an index into the bake's views).
  void setWeights(const TriangleMesh& skin, const VertexWeights& weights, size_t view);
  bool hasGeometry() const { return bool(skin_); }
  bool hasMaps() const { return bool(faceMap_); }
  glm::vec3 center() const { return center_; }
  float radius() const { return radius_; }

  // Inside a pass over a kColorFormat + D32 target: the head seen by `clipFromModel`.
  // Silhouette: one flat colour, `tint`.
  void draw(VkCommandBuffer cmd, const glm::mat4& clipFromModel, bool hair, Look look = Look::Textured,
            const glm::vec4& tint = glm::vec4(1.0f)) const;

  // Renders into `target` (cleared to `clear`) and leaves its colour ready to sample.
  void render(VkCommandBuffer cmd, OffscreenTarget& target, const glm::mat4& clipFromModel, const glm::vec4& clear,
              bool imageViewport, bool hair, Look look = Look::Textured, const glm::vec4& tint = glm::vec4(1.0f)) const;

private:
  gpu::Context& ctx_;
  MeshPipeline pipeline_;
  gpu::Sampler sampler_;
  gpu::GpuMesh skin_, hair_, leftEye_, rightEye_, weighted_;
  gpu::GpuImage faceMap_, hairMap_, eyeMap_, white_, ramp_;
  VkDescriptorSet faceSet_ = VK_NULL_HANDLE, hairSet_ = VK_NULL_HANDLE, eyeSet_ = VK_NULL_HANDLE;
  VkDescriptorSet whiteSet_ = VK_NULL_HANDLE, rampSet_ = VK_NULL_HANDLE;
  glm::vec3 center_{0.0f};
  float radius_ = 0.15f;
};

}  // namespace facestyler::editor
