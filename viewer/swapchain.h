// The swapchain and its per-image views and present semaphores. Re-created on
// resize or when presentation reports it out of date.
#pragma once

#include "gpu/device_handle.h"
#include "gpu/sync.h"

#include <vulkan/vulkan.h>

#include <optional>
#include <vector>

namespace facestyler::gpu {
class Context;
}

namespace facestyler::viewer {

class Swapchain {
public:
  Swapchain(gpu::Context& ctx, VkSurfaceKHR surface, VkExtent2D size);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // Waits for the device and rebuilds for `size`.
  void recreate(VkExtent2D size);

  // Index of the next image, or nullopt when the swapchain must be re-created.
  std::optional<uint32_t> acquire(VkSemaphore imageAvailable);
  // False when the swapchain must be re-created.
  bool present(uint32_t image);

  VkFormat format() const { return format_; }
  VkExtent2D extent() const { return extent_; }
  VkImage image(uint32_t i) const { return images_[i]; }
  VkImageView view(uint32_t i) const { return views_[i].get(); }
  // Signalled by the frame that renders image i, waited on by its present.
  VkSemaphore renderFinished(uint32_t i) const { return renderFinished_[i].get(); }
  uint32_t imageCount() const { return uint32_t(images_.size()); }
  VkPresentModeKHR presentMode() const { return presentMode_; }

private:
  void build(VkExtent2D size, VkSwapchainKHR old);
  void destroyViews();

  gpu::Context& ctx_;
  VkSurfaceKHR surface_;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkPresentModeKHR presentMode_ = VK_PRESENT_MODE_FIFO_KHR;
  VkExtent2D extent_{};
  std::vector<VkImage> images_;
  std::vector<gpu::DeviceHandle<VkImageView, vkDestroyImageView>> views_;
  std::vector<gpu::Semaphore> renderFinished_;
};

}  // namespace facestyler::viewer
