// A 2D VkImage with its own memory and one view over all of it.
#pragma once

#include "gpu/device_handle.h"
#include "gpu/memory.h"

namespace facestyler::gpu {

struct ImageDesc {
  uint32_t width = 0;
  uint32_t height = 0;
  VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
  VkImageUsageFlags usage = 0;
  // A second view in another (compatible) format, e.g. raw UNORM bytes of an sRGB image.
  VkFormat alternateViewFormat = VK_FORMAT_UNDEFINED;
};

class GpuImage {
public:
  GpuImage() = default;
  // Checks the size against maxImageDimension2D; throws Error(Limit).
  GpuImage(const Device& device, const ImageDesc& desc);

  VkImage get() const { return image_.get(); }
  VkImageView view() const { return view_.get(); }
  VkImageView alternateView() const { return alternateView_.get(); }
  const ImageDesc& desc() const { return desc_; }
  VkExtent2D extent() const { return {desc_.width, desc_.height}; }
  VkImageAspectFlags aspect() const;
  explicit operator bool() const { return bool(image_); }

private:
  ImageDesc desc_;
  // Declaration order = reverse destruction order: view, then image, then memory.
  DeviceMemory memory_;
  DeviceHandle<VkImage, vkDestroyImage> image_;
  DeviceHandle<VkImageView, vkDestroyImageView> view_;
  DeviceHandle<VkImageView, vkDestroyImageView> alternateView_;
};

bool isDepthFormat(VkFormat format);
// Bytes per texel of the colour/depth formats the engine uses.
uint32_t texelSize(VkFormat format);

}  // namespace facestyler::gpu
