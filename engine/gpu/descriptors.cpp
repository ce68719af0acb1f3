#include "gpu/descriptors.h"

#include "gpu/check.h"

namespace facestyler::gpu {

DescriptorSetLayout createDescriptorSetLayout(VkDevice device, std::initializer_list<Binding> bindings) {
  std::vector<VkDescriptorSetLayoutBinding> vkBindings;
  for (const Binding& b : bindings) vkBindings.push_back({b.binding, b.type, b.count, b.stages, nullptr});
  VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  info.bindingCount = uint32_t(vkBindings.size());
  info.pBindings = vkBindings.data();
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  FS_VK_CHECK(vkCreateDescriptorSetLayout(device, &info, nullptr, &layout));
  return DescriptorSetLayout(device, layout);
}

DescriptorPool createDescriptorPool(VkDevice device, uint32_t maxSets,
                                    std::initializer_list<VkDescriptorPoolSize> sizes) {
  std::vector<VkDescriptorPoolSize> poolSizes(sizes);
  VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  info.maxSets = maxSets;
  info.poolSizeCount = uint32_t(poolSizes.size());
  info.pPoolSizes = poolSizes.data();
  VkDescriptorPool pool = VK_NULL_HANDLE;
  FS_VK_CHECK(vkCreateDescriptorPool(device, &info, nullptr, &pool));
  return DescriptorPool(device, pool);
}

VkDescriptorSet allocateDescriptorSet(VkDevice device, VkDescriptorPool pool, VkDescriptorSetLayout layout) {
  VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  info.descriptorPool = pool;
  info.descriptorSetCount = 1;
  info.pSetLayouts = &layout;
  VkDescriptorSet set = VK_NULL_HANDLE;
  FS_VK_CHECK(vkAllocateDescriptorSets(device, &info, &set));
  return set;
}

void writeCombinedImageSampler(VkDevice device, VkDescriptorSet set, uint32_t binding, VkImageView view,
                               VkSampler sampler, uint32_t arrayElement, VkImageLayout layout) {
  VkDescriptorImageInfo image{sampler, view, layout};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set;
  write.dstBinding = binding;
  write.dstArrayElement = arrayElement;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  write.pImageInfo = &image;
  vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
}

void writeStorageImage(VkDevice device, VkDescriptorSet set, uint32_t binding, VkImageView view) {
  VkDescriptorImageInfo image{VK_NULL_HANDLE, view, VK_IMAGE_LAYOUT_GENERAL};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set;
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
  write.pImageInfo = &image;
  vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
}

void writeBuffer(VkDevice device, VkDescriptorSet set, uint32_t binding, VkDescriptorType type, VkBuffer buffer,
                 VkDeviceSize offset, VkDeviceSize range) {
  VkDescriptorBufferInfo info{buffer, offset, range};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set;
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = type;
  write.pBufferInfo = &info;
  vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
}

}  // namespace facestyler::gpu
