#include "gpu/sampler.h"

#include "gpu/check.h"

namespace facestyler::gpu {
namespace {

Sampler create(VkDevice device, VkFilter filter, VkSamplerAddressMode address) {
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = filter;
  info.minFilter = filter;
  info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  info.addressModeU = info.addressModeV = info.addressModeW = address;
  info.maxLod = 0.0f;
  info.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
  VkSampler sampler = VK_NULL_HANDLE;
  FS_VK_CHECK(vkCreateSampler(device, &info, nullptr, &sampler));
  return Sampler(device, sampler);
}

}  // namespace

Sampler createLinearSampler(VkDevice device, VkSamplerAddressMode address) {
  return create(device, VK_FILTER_LINEAR, address);
}

Sampler createNearestSampler(VkDevice device) {
  return create(device, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
}

}  // namespace facestyler::gpu
