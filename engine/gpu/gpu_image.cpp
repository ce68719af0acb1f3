#include "gpu/gpu_image.h"

#include "core/error.h"
#include "gpu/check.h"
#include "gpu/device.h"

#include <string>

namespace facestyler::gpu {

bool isDepthFormat(VkFormat format) {
  return format == VK_FORMAT_D32_SFLOAT || format == VK_FORMAT_D16_UNORM || format == VK_FORMAT_D24_UNORM_S8_UINT ||
         format == VK_FORMAT_D32_SFLOAT_S8_UINT;
}

uint32_t texelSize(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R8_UNORM: return 1;
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_D32_SFLOAT: return 4;
    case VK_FORMAT_R16G16B16A16_SFLOAT: return 8;
    case VK_FORMAT_R32G32B32A32_SFLOAT: return 16;
    default: throw Error(ErrorKind::InvalidInput, "unsupported image format " + std::to_string(int(format)));
  }
}

VkImageAspectFlags GpuImage::aspect() const {
  return isDepthFormat(desc_.format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
}

GpuImage::GpuImage(const Device& device, const ImageDesc& desc) : desc_(desc) {
  const uint32_t maxSide = device.limits().maxImageDimension2D;
  if (desc.width == 0 || desc.height == 0 || desc.width > maxSide || desc.height > maxSide)
    throw Error(ErrorKind::Limit, "image of " + std::to_string(desc.width) + "x" + std::to_string(desc.height) +
                                      " exceeds the device limit of " + std::to_string(maxSide) + " per side");
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = desc.format;
  info.extent = {desc.width, desc.height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = desc.usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  if (desc.alternateViewFormat != VK_FORMAT_UNDEFINED) info.flags |= VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT;
  VkImage image = VK_NULL_HANDLE;
  FS_VK_CHECK(vkCreateImage(device.get(), &info, nullptr, &image));
  image_ = DeviceHandle<VkImage, vkDestroyImage>(device.get(), image);

  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device.get(), image, &req);
  memory_ = allocateMemory(device, req, MemoryUsage::DeviceLocal);
  FS_VK_CHECK(vkBindImageMemory(device.get(), image, memory_.get(), 0));

  constexpr VkImageUsageFlags viewUsages = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                           VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                           VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
  if (!(desc.usage & viewUsages)) return;  // transfer-only images have no view
  VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  viewInfo.image = image;
  viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
  viewInfo.format = desc.format;
  viewInfo.subresourceRange = {aspect(), 0, 1, 0, 1};
  VkImageView view = VK_NULL_HANDLE;
  FS_VK_CHECK(vkCreateImageView(device.get(), &viewInfo, nullptr, &view));
  view_ = DeviceHandle<VkImageView, vkDestroyImageView>(device.get(), view);
  if (desc.alternateViewFormat != VK_FORMAT_UNDEFINED) {
    viewInfo.format = desc.alternateViewFormat;
    FS_VK_CHECK(vkCreateImageView(device.get(), &viewInfo, nullptr, &view));
    alternateView_ = DeviceHandle<VkImageView, vkDestroyImageView>(device.get(), view);
  }
}

}  // namespace facestyler::gpu
