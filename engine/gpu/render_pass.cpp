#include "gpu/render_pass.h"

namespace facestyler {
namespace {

void begin(VkCommandBuffer cmd, VkExtent2D extent, const Attachment& color, const Attachment& depth,
           const glm::vec4* clearColor, float clearDepth) {
  // Cleared contents need not be preserved: transition from UNDEFINED.
  gpu::ImageState from = *color.state;
  if (clearColor) from.layout = VK_IMAGE_LAYOUT_UNDEFINED;
  gpu::imageBarrier(cmd, color.image, VK_IMAGE_ASPECT_COLOR_BIT, from, gpu::state::ColorAttachment);
  *color.state = gpu::state::ColorAttachment;

  VkRenderingAttachmentInfo colorInfo{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  colorInfo.imageView = color.view;
  colorInfo.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  colorInfo.loadOp = clearColor ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
  colorInfo.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  if (clearColor) colorInfo.clearValue.color = {{clearColor->r, clearColor->g, clearColor->b, clearColor->a}};

  VkRenderingAttachmentInfo depthInfo{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  if (depth.image != VK_NULL_HANDLE) {
    gpu::ImageState depthFrom = *depth.state;
    depthFrom.layout = VK_IMAGE_LAYOUT_UNDEFINED;
    gpu::imageBarrier(cmd, depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, depthFrom, gpu::state::DepthAttachment);
    *depth.state = gpu::state::DepthAttachment;
    depthInfo.imageView = depth.view;
    depthInfo.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depthInfo.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depthInfo.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    depthInfo.clearValue.depthStencil = {clearDepth, 0};
  }

  VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
  info.renderArea = {{0, 0}, extent};
  info.layerCount = 1;
  info.colorAttachmentCount = 1;
  info.pColorAttachments = &colorInfo;
  info.pDepthAttachment = depth.image != VK_NULL_HANDLE ? &depthInfo : nullptr;
  vkCmdBeginRendering(cmd, &info);
  setViewportAndScissor(cmd, extent);
}

}  // namespace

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
               const glm::vec4& clearColor, float clearDepth) {
  begin(cmd, extent, color, depth, &clearColor, clearDepth);
}

void beginPassLoad(VkCommandBuffer cmd, VkExtent2D extent, const Attachment& color, const Attachment& depth,
                   float clearDepth) {
  begin(cmd, extent, color, depth, nullptr, clearDepth);
}

}  // namespace facestyler
