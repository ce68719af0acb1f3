// Begins a dynamic-rendering pass over one colour and an optional depth
// attachment, cleared, with the barriers from each attachment's last state.
// Shared by offscreen targets and the viewer's swapchain images.
#pragma once

#include "gpu/barrier.h"

#include <glm/glm.hpp>

namespace facestyler {

struct Attachment {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  gpu::ImageState* state = nullptr;  // updated to the attachment state
};

void beginPass(VkCommandBuffer cmd, VkExtent2D extent, const Attachment& color, const Attachment& depth,
               const glm::vec4& clearColor, float clearDepth = 1.0f);
// Same, keeping the colour contents (load) instead of clearing them.
void beginPassLoad(VkCommandBuffer cmd, VkExtent2D extent, const Attachment& color, const Attachment& depth,
                   float clearDepth = 1.0f);

// Viewport in Vulkan's own orientation (clip y = -1 is the first row): for
// passes whose clip coordinates are image coordinates (depth maps, bakes).
void setImageViewport(VkCommandBuffer cmd, VkExtent2D extent);

// Viewport (with y pointing up, the usual GL convention) and scissor for `extent`.
void setViewportAndScissor(VkCommandBuffer cmd, VkExtent2D extent);

}  // namespace facestyler
