#include "render/offscreen_target.h"

#include "gpu/context.h"
#include "gpu/readback.h"

namespace facestyler {

void setViewportAndScissor(VkCommandBuffer cmd, VkExtent2D extent) {
  // Negative height flips y so clip-space +y is up (glm's convention).
  VkViewport viewport{0.0f, float(extent.height), float(extent.width), -float(extent.height), 0.0f, 1.0f};
  VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

OffscreenTarget::OffscreenTarget(gpu::Context& ctx, uint32_t width, uint32_t height, VkFormat colorFormat,
                                 VkFormat depthFormat)
    : color_(ctx.device(), {width, height, colorFormat,
                            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                VK_IMAGE_USAGE_SAMPLED_BIT}) {
  if (depthFormat != VK_FORMAT_UNDEFINED)
    depth_ = gpu::GpuImage(ctx.device(), {width, height, depthFormat,
                                          VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
                                              VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT});
}

void OffscreenTarget::begin(VkCommandBuffer cmd, const glm::vec4& clearColor, float clearDepth) {
  // Contents are cleared, so the previous layout need not be preserved.
  gpu::ImageState discard = colorState_;
  discard.layout = VK_IMAGE_LAYOUT_UNDEFINED;
  gpu::imageBarrier(cmd, color_.get(), VK_IMAGE_ASPECT_COLOR_BIT, discard, gpu::state::ColorAttachment);
  colorState_ = gpu::state::ColorAttachment;

  VkRenderingAttachmentInfo colorAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  colorAttachment.imageView = color_.view();
  colorAttachment.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  colorAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  colorAttachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  colorAttachment.clearValue.color = {{clearColor.r, clearColor.g, clearColor.b, clearColor.a}};

  VkRenderingAttachmentInfo depthAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  if (depth_) {
    gpu::ImageState depthDiscard = depthState_;
    depthDiscard.layout = VK_IMAGE_LAYOUT_UNDEFINED;
    gpu::imageBarrier(cmd, depth_.get(), VK_IMAGE_ASPECT_DEPTH_BIT, depthDiscard, gpu::state::DepthAttachment);
    depthState_ = gpu::state::DepthAttachment;
    depthAttachment.imageView = depth_.view();
    depthAttachment.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depthAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depthAttachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    depthAttachment.clearValue.depthStencil = {clearDepth, 0};
  }

  VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
  info.renderArea = {{0, 0}, extent()};
  info.layerCount = 1;
  info.colorAttachmentCount = 1;
  info.pColorAttachments = &colorAttachment;
  info.pDepthAttachment = depth_ ? &depthAttachment : nullptr;
  vkCmdBeginRendering(cmd, &info);
  setViewportAndScissor(cmd, extent());
}

void OffscreenTarget::end(VkCommandBuffer cmd) { vkCmdEndRendering(cmd); }

Image8 OffscreenTarget::readColor(gpu::Context& ctx) const {
  return gpu::readbackImage8(ctx, color_, colorState_);
}

}  // namespace facestyler
