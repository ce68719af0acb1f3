// Begins a dynamic-rendering pass over an optional colour and an optional
// depth attachment, with the barriers from each attachment's last state: the
// one way every pass begins (offscreen targets, the bake's maps, the window
// programs' swapchain images).
#pragma once

#include "gpu/barrier.h"

#include <glm/glm.hpp>

namespace facestyler::gpu {

struct Attachment {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  ImageState* state = nullptr;  // updated to the attachment state
};

// What happens to the attachments' contents, and the pass's viewport. An
// attachment whose image is VK_NULL_HANDLE is not part of the pass.
struct PassOptions {
  enum class Colour { Clear, Load, Overwritten };  // Overwritten: every texel is drawn, the old ones are not read
  Colour colour = Colour::Clear;
  glm::vec4 clearColor{0.0f};
  float clearDepth = 1.0f;
  bool keepDepth = true;       // false: the depth is not stored at the end (no one reads it)
  bool imageViewport = false;  // Vulkan's orientation (setImageViewport), else y up (setViewportAndScissor)
};

void beginPass(VkCommandBuffer cmd, VkExtent2D extent, const Attachment& color, const Attachment& depth,
               const PassOptions& options);
// The common cases: colour cleared to `clearColor`, or kept (loaded).
void beginPass(VkCommandBuffer cmd, VkExtent2D extent, const Attachment& color, const Attachment& depth,
               const glm::vec4& clearColor, float clearDepth = 1.0f);
void beginPassLoad(VkCommandBuffer cmd, VkExtent2D extent, const Attachment& color, const Attachment& depth,
                   float clearDepth = 1.0f);

// Viewport in Vulkan's own orientation (clip y = -1 is the first row): for
// passes whose clip coordinates are image coordinates (depth maps, bakes).
void setImageViewport(VkCommandBuffer cmd, VkExtent2D extent);

// Viewport (with y pointing up, the usual GL convention) and scissor for `extent`.
void setViewportAndScissor(VkCommandBuffer cmd, VkExtent2D extent);

}  // namespace facestyler::gpu
