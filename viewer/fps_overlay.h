// The on-screen frame rate: a small texture with the number, refreshed twice a
// second through a staging copy recorded into the frame, drawn in the corner.
#pragma once

#include "gpu/buffer.h"
#include "gpu/gpu_image.h"
#include "gpu/sampler.h"
#include "gpu/gpu_mesh.h"
#include "render/mesh_pipeline.h"

namespace facestyler::gpu {
class Context;
}

namespace facestyler::viewer {

class FpsOverlay {
public:
  FpsOverlay(gpu::Context& ctx, VkFormat colorFormat, VkFormat depthFormat);
  void setFps(double fps);                                  // redraws the texture if the number changed
  void recordUpload(VkCommandBuffer cmd);                   // outside a pass
  void draw(VkCommandBuffer cmd, VkExtent2D extent) const;  // inside the pass, over everything

private:
  static constexpr int kWidth = 32, kHeight = 16;
  MeshPipeline pipeline_;
  gpu::GpuMesh quad_;
  gpu::GpuImage texture_;
  gpu::Buffer staging_;
  gpu::Sampler sampler_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  int shown_ = -1;
  bool dirty_ = false;
};

}  // namespace facestyler::viewer
