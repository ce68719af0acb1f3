#include "gpu/render_pass.h"

namespace facestyler::gpu {
void setImageViewport(VkCommandBuffer cmd, VkExtent2D extent) {
  VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void setViewportAndScissor(VkCommandBuffer cmd, VkExtent2D extent) {
  // Negative height flips y so clip-space +y is up (glm's convention).
  VkViewport viewport{0.0f, float(extent.height), float(extent.width), -float(extent.height), 0.0f, 1.0f};
  VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void beginPass(VkCommandBuffer cmd, VkExtent2D extent, const Attachment& color, const Attachment& depth,
               const PassOptions& o) {
  using Colour = PassOptions::Colour;
  VkRenderingAttachmentInfo colorInfo{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  if (color.image != VK_NULL_HANDLE) {
    // Contents not loaded need not be preserved: transition from UNDEFINED.
    gpu::ImageState from = *color.state;
    if (o.colour != Colour::Load) from.layout = VK_IMAGE_LAYOUT_UNDEFINED;
    gpu::imageBarrier(cmd, color.image, VK_IMAGE_ASPECT_COLOR_BIT, from, gpu::state::ColorAttachment);
    *color.state = gpu::state::ColorAttachment;
    colorInfo.imageView = color.view;
    colorInfo.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    colorInfo.loadOp = o.colour == Colour::Clear  ? VK_ATTACHMENT_LOAD_OP_CLEAR
                       : o.colour == Colour::Load ? VK_ATTACHMENT_LOAD_OP_LOAD
                                                  : VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    colorInfo.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    colorInfo.clearValue.color = {{o.clearColor.r, o.clearColor.g, o.clearColor.b, o.clearColor.a}};
  }
  VkRenderingAttachmentInfo depthInfo{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  if (depth.image != VK_NULL_HANDLE) {
    gpu::ImageState depthFrom = *depth.state;
    depthFrom.layout = VK_IMAGE_LAYOUT_UNDEFINED;  // always cleared
    gpu::imageBarrier(cmd, depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, depthFrom, gpu::state::DepthAttachment);
    *depth.state = gpu::state::DepthAttachment;
    depthInfo.imageView = depth.view;
    depthInfo.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depthInfo.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depthInfo.storeOp = o.keepDepth ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depthInfo.clearValue.depthStencil = {o.clearDepth, 0};
  }

  VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
  info.renderArea = {{0, 0}, extent};
  info.layerCount = 1;
  info.colorAttachmentCount = color.image != VK_NULL_HANDLE ? 1 : 0;
  info.pColorAttachments = color.image != VK_NULL_HANDLE ? &colorInfo : nullptr;
  info.pDepthAttachment = depth.image != VK_NULL_HANDLE ? &depthInfo : nullptr;
  vkCmdBeginRendering(cmd, &info);
  if (o.imageViewport) setImageViewport(cmd, extent);
  else
    setViewportAndScissor(cmd, extent);
}

void beginPass(VkCommandBuffer cmd, VkExtent2D extent, const Attachment& color, const Attachment& depth,
               const glm::vec4& clearColor, float clearDepth) {
  beginPass(cmd, extent, color, depth, {.clearColor = clearColor, .clearDepth = clearDepth});
}

void beginPassLoad(VkCommandBuffer cmd, VkExtent2D extent, const Attachment& color, const Attachment& depth,
                   float clearDepth) {
  beginPass(cmd, extent, color, depth, {.colour = PassOptions::Colour::Load, .clearDepth = clearDepth});
}

}  // namespace facestyler::gpu
