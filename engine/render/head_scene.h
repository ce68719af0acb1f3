// The reconstructed head on the GPU: skin with its face map, hair with its
// map, two eyeballs. Textures are uploaded once, when the scene is built.
#pragma once

#include "gpu/gpu_image.h"
#include "gpu/sampler.h"
#include "image/image.h"
#include "mesh/triangle_mesh.h"
#include "render/gpu_mesh.h"
#include "render/mesh_pipeline.h"

#include <optional>

namespace facestyler::gpu {
class Context;
}

namespace facestyler {

struct HeadAssets {
  TriangleMesh skin;  // uv = face-map coordinates (u may pass 1 across the seam)
  Image8 faceMap;
  std::optional<TriangleMesh> hair;
  Image8 hairMap;
  TriangleMesh leftEye, rightEye;
  Image8 eyeTexture;
};

class HeadScene {
public:
  HeadScene(gpu::Context& ctx, const HeadAssets& assets, VkFormat colorFormat, VkFormat depthFormat);

  // Records the head seen through `viewProj` (clip from model), rotated by `model`.
  void draw(VkCommandBuffer cmd, const glm::mat4& viewProj, const glm::mat4& model, bool textured = true) const;

  glm::vec3 center() const { return center_; }
  float radius() const { return radius_; }

private:
  MeshPipeline pipeline_;
  gpu::Sampler repeatU_;
  GpuMesh skin_, hair_, leftEye_, rightEye_;
  gpu::GpuImage faceMap_, hairMap_, eyeTexture_;
  VkDescriptorSet faceSet_ = VK_NULL_HANDLE, hairSet_ = VK_NULL_HANDLE, eyeSet_ = VK_NULL_HANDLE;
  glm::vec3 center_{0.0f};
  float radius_ = 1.0f;
};

// A still of the head from `yawDegrees` to the person's left (0 = front),
// perspective, lit, as PNG-ready RGBA.
Image8 renderHeadPreview(gpu::Context& ctx, const HeadAssets& assets, float yawDegrees, uint32_t size);

}  // namespace facestyler
