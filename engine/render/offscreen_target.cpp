#include "render/offscreen_target.h"

#include "gpu/context.h"
#include "gpu/readback.h"
#include "gpu/render_pass.h"

namespace facestyler {

OffscreenTarget::OffscreenTarget(gpu::Context& ctx, uint32_t width, uint32_t height, VkFormat colorFormat,
                                 VkFormat depthFormat)
    : color_(ctx.device(), {width, height, colorFormat,
                            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT}) {
  if (depthFormat != VK_FORMAT_UNDEFINED)
    depth_ = gpu::GpuImage(ctx.device(), {width, height, depthFormat,
                                          VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
                                              VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT});
}

void OffscreenTarget::begin(VkCommandBuffer cmd, const glm::vec4& clearColor, float clearDepth) {
  gpu::beginPass(cmd, extent(), {color_.get(), color_.view(), &colorState_},
                 {depth_ ? depth_.get() : VK_NULL_HANDLE, depth_ ? depth_.view() : VK_NULL_HANDLE, &depthState_},
                 clearColor, clearDepth);
}

void OffscreenTarget::end(VkCommandBuffer cmd) { vkCmdEndRendering(cmd); }

Image8 OffscreenTarget::readColor(gpu::Context& ctx) const { return gpu::readbackImage8(ctx, color_, colorState_); }

}  // namespace facestyler
