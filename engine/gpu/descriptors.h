// Descriptor set layouts, pools and the writes that fill sets.
#pragma once

#include "gpu/device_handle.h"

#include <initializer_list>
#include <vector>

namespace facestyler::gpu {

using DescriptorSetLayout = DeviceHandle<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using DescriptorPool = DeviceHandle<VkDescriptorPool, vkDestroyDescriptorPool>;

struct Binding {
  uint32_t binding;
  VkDescriptorType type;
  VkShaderStageFlags stages;
  uint32_t count = 1;
};

DescriptorSetLayout createDescriptorSetLayout(VkDevice device, std::initializer_list<Binding> bindings);
DescriptorPool createDescriptorPool(VkDevice device, uint32_t maxSets, std::initializer_list<VkDescriptorPoolSize> sizes);
VkDescriptorSet allocateDescriptorSet(VkDevice device, VkDescriptorPool pool, VkDescriptorSetLayout layout);

// Write helpers.
void writeCombinedImageSampler(VkDevice device, VkDescriptorSet set, uint32_t binding, VkImageView view,
                               VkSampler sampler, uint32_t arrayElement = 0,
                               VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
void writeStorageImage(VkDevice device, VkDescriptorSet set, uint32_t binding, VkImageView view);
void writeBuffer(VkDevice device, VkDescriptorSet set, uint32_t binding, VkDescriptorType type, VkBuffer buffer,
                 VkDeviceSize offset = 0, VkDeviceSize range = VK_WHOLE_SIZE);

}  // namespace facestyler::gpu
