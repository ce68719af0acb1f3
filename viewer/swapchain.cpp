#include "swapchain.h"

#include "core/error.h"
#include "gpu/check.h"
#include "gpu/context.h"

#include <algorithm>
#include <cstdlib>
#include <string>

namespace facestyler::viewer {

Swapchain::Swapchain(gpu::Context& ctx, VkSurfaceKHR surface, VkExtent2D size) : ctx_(ctx), surface_(surface) {
  build(size, VK_NULL_HANDLE);
}

Swapchain::~Swapchain() {
  destroyViews();
  if (swapchain_ != VK_NULL_HANDLE) vkDestroySwapchainKHR(ctx_.vkDevice(), swapchain_, nullptr);
}

void Swapchain::destroyViews() {
  views_.clear();
  renderFinished_.clear();
}

void Swapchain::recreate(VkExtent2D size) {
  ctx_.device().waitIdle();
  destroyViews();
  VkSwapchainKHR old = swapchain_;
  swapchain_ = VK_NULL_HANDLE;
  build(size, old);
  vkDestroySwapchainKHR(ctx_.vkDevice(), old, nullptr);
}

void Swapchain::build(VkExtent2D size, VkSwapchainKHR old) {
  const VkPhysicalDevice pd = ctx_.device().physical();
  const VkSurfaceKHR surface = surface_;
  VkSurfaceCapabilitiesKHR caps;
  FS_VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(pd, surface, &caps));
  uint32_t count = 0;
  FS_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &count, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(count);
  FS_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &count, formats.data()));
  if (formats.empty()) throw Error(ErrorKind::MissingFeature, "the window surface offers no formats");
  VkSurfaceFormatKHR chosen = formats[0];
  for (const VkSurfaceFormatKHR& f : formats)
    if ((f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) &&
        f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR)
      chosen = f;
  format_ = chosen.format;

  extent_ = caps.currentExtent.width != UINT32_MAX
                ? caps.currentExtent
                : VkExtent2D{std::clamp(size.width, caps.minImageExtent.width, caps.maxImageExtent.width),
                             std::clamp(size.height, caps.minImageExtent.height, caps.maxImageExtent.height)};
  uint32_t imageCount = caps.minImageCount + 1;
  if (caps.maxImageCount) imageCount = std::min(imageCount, caps.maxImageCount);

  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = surface;
  info.minImageCount = imageCount;
  info.imageFormat = chosen.format;
  info.imageColorSpace = chosen.colorSpace;
  info.imageExtent = extent_;
  info.imageArrayLayers = 1;
  info.imageUsage =
      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  // Unthrottled when the driver allows it, so the frame rate shows the renderer's speed.
  uint32_t modeCount = 0;
  FS_VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(pd, surface, &modeCount, nullptr));
  std::vector<VkPresentModeKHR> modes(modeCount);
  FS_VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(pd, surface, &modeCount, modes.data()));
  info.presentMode = VK_PRESENT_MODE_FIFO_KHR;
  for (VkPresentModeKHR m : modes)
    if (m == VK_PRESENT_MODE_MAILBOX_KHR ||
        (m == VK_PRESENT_MODE_IMMEDIATE_KHR && info.presentMode != VK_PRESENT_MODE_MAILBOX_KHR))
      info.presentMode = m;
  // FACESTYLER_PRESENT_MODE=immediate|mailbox|fifo picks one the surface offers (benchmarks).
  if (const char* want = std::getenv("FACESTYLER_PRESENT_MODE")) {
    const std::string w = want;
    const VkPresentModeKHR m = w == "immediate" ? VK_PRESENT_MODE_IMMEDIATE_KHR
                               : w == "mailbox" ? VK_PRESENT_MODE_MAILBOX_KHR
                                                : VK_PRESENT_MODE_FIFO_KHR;
    if (std::find(modes.begin(), modes.end(), m) != modes.end()) info.presentMode = m;
  }
  presentMode_ = info.presentMode;
  info.clipped = VK_TRUE;
  info.oldSwapchain = old;
  FS_VK_CHECK(vkCreateSwapchainKHR(ctx_.vkDevice(), &info, nullptr, &swapchain_));

  FS_VK_CHECK(vkGetSwapchainImagesKHR(ctx_.vkDevice(), swapchain_, &count, nullptr));
  images_.resize(count);
  FS_VK_CHECK(vkGetSwapchainImagesKHR(ctx_.vkDevice(), swapchain_, &count, images_.data()));
  for (VkImage image : images_) {
    VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    viewInfo.image = image;
    viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = format_;
    viewInfo.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    FS_VK_CHECK(vkCreateImageView(ctx_.vkDevice(), &viewInfo, nullptr, &view));
    views_.emplace_back(ctx_.vkDevice(), view);
    renderFinished_.push_back(gpu::createSemaphore(ctx_.vkDevice()));
  }
}

std::optional<uint32_t> Swapchain::acquire(VkSemaphore imageAvailable) {
  uint32_t index = 0;
  const VkResult r =
      vkAcquireNextImageKHR(ctx_.vkDevice(), swapchain_, UINT64_MAX, imageAvailable, VK_NULL_HANDLE, &index);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) return std::nullopt;
  if (r != VK_SUBOPTIMAL_KHR) FS_VK_CHECK(r);
  return index;
}

bool Swapchain::present(uint32_t image) {
  VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  const VkSemaphore wait = renderFinished_[image].get();
  info.waitSemaphoreCount = 1;
  info.pWaitSemaphores = &wait;
  info.swapchainCount = 1;
  info.pSwapchains = &swapchain_;
  info.pImageIndices = &image;
  const VkResult r = vkQueuePresentKHR(ctx_.device().queue(), &info);
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) return false;
  FS_VK_CHECK(r);
  return true;
}

}  // namespace facestyler::viewer
