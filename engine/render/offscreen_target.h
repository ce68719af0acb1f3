// A colour + depth render target the engine owns and reads back: the headless
// path for tests, bakes, previews and benchmarks.
#pragma once

#include "gpu/barrier.h"
#include "gpu/gpu_image.h"
#include "image/image.h"
#include "gpu/render_pass.h"

#include <glm/glm.hpp>

namespace facestyler::gpu {
class Context;
}

namespace facestyler {

class OffscreenTarget {
public:
  OffscreenTarget(gpu::Context& ctx, uint32_t width, uint32_t height, VkFormat colorFormat = VK_FORMAT_R8G8B8A8_SRGB,
                  VkFormat depthFormat = VK_FORMAT_D32_SFLOAT);

  // Transitions, clears and begins dynamic rendering; sets viewport and scissor.
  void begin(VkCommandBuffer cmd, const glm::vec4& clearColor, float clearDepth = 1.0f);
  void end(VkCommandBuffer cmd);
  // The attachments, for passes begun elsewhere (TalkingHead::begin).
  gpu::Attachment colorAttachment() { return {color_.get(), color_.view(), &colorState_}; }
  gpu::Attachment depthAttachment() { return {depth_.get(), depth_.view(), &depthState_}; }

  const gpu::GpuImage& color() const { return color_; }
  const gpu::GpuImage& depth() const { return depth_; }
  VkExtent2D extent() const { return color_.extent(); }
  // State of the colour image after end() (for readback).
  const gpu::ImageState& colorState() const { return colorState_; }
  const gpu::ImageState& depthState() const { return depthState_; }

  Image8 readColor(gpu::Context& ctx) const;

private:
  gpu::GpuImage color_;
  gpu::GpuImage depth_;
  gpu::ImageState colorState_ = gpu::state::Undefined;
  gpu::ImageState depthState_ = gpu::state::Undefined;
};

}  // namespace facestyler
