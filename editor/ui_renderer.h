// Dear ImGui's draw lists on the engine's Vulkan: one alpha-blended pipeline
// on dynamic rendering (shaders/ui.vert + ui.frag, embedded), the font atlas
// and any image the panels show as textures (an ImTextureID is the image's
// descriptor set), vertex and index buffers per frame in flight. The package's
// own Vulkan backend needs a render pass; this one draws into whatever pass
// the frame has begun.
#pragma once

#include "gpu/buffer.h"
#include "gpu/descriptors.h"
#include "gpu/gpu_image.h"
#include "gpu/pipeline.h"
#include "gpu/sampler.h"

#include <imgui.h>

#include <vector>

namespace facestyler::gpu {
class Context;
}

namespace facestyler::editor {

class UiRenderer {
public:
  static constexpr uint32_t kMaxTextures = 256;

  // Builds the pipeline for `colorFormat` and uploads the current ImGui
  // context's font atlas (ImGui::CreateContext first).
  UiRenderer(gpu::Context& ctx, VkFormat colorFormat, uint32_t framesInFlight);
  ~UiRenderer();
  UiRenderer(const UiRenderer&) = delete;
  UiRenderer& operator=(const UiRenderer&) = delete;

  // A texture the panels can draw (ImGui::Image): `view` in ShaderRead
  // layout whenever a frame that draws it runs. Lives as long as the renderer.
  ImTextureID addTexture(VkImageView view);

  // Inside a rendering pass over a `colorFormat` target: writes the frame's
  // vertices into slot `slot`'s buffers (that slot's previous frame must be
  // done: gpu::FrameRing::begin waits for it) and draws them.
  void record(VkCommandBuffer cmd, const ImDrawData& data, uint32_t slot);

private:
  struct SlotBuffers {
    gpu::Buffer vertices, indices;
  };
  gpu::Context& ctx_;
  bool srgbTarget_;
  gpu::DescriptorSetLayout setLayout_;
  gpu::DescriptorPool pool_;
  gpu::PipelineLayout layout_;
  gpu::Pipeline pipeline_;
  gpu::Sampler sampler_;
  gpu::GpuImage font_;
  uint32_t texturesMade_ = 0;
  std::vector<SlotBuffers> slots_;
};

}  // namespace facestyler::editor
