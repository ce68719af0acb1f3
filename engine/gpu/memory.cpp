#include "gpu/memory.h"

#include "core/error.h"
#include "gpu/check.h"
#include "gpu/device.h"

namespace facestyler::gpu {

uint32_t findMemoryType(const Device& device, uint32_t typeBits, MemoryUsage usage) {
  const VkPhysicalDeviceMemoryProperties& mem = device.info().memory;
  VkMemoryPropertyFlags required = 0, preferred = 0;
  switch (usage) {
    case MemoryUsage::DeviceLocal: preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT; break;
    case MemoryUsage::Upload:
      required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
      break;
    case MemoryUsage::Readback:
      required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
      preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
      break;
  }
  uint32_t fallback = UINT32_MAX;
  for (uint32_t i = 0; i < mem.memoryTypeCount; ++i) {
    if (!(typeBits & (1u << i))) continue;
    const VkMemoryPropertyFlags flags = mem.memoryTypes[i].propertyFlags;
    if ((flags & required) != required) continue;
    if ((flags & preferred) == preferred) return i;
    if (fallback == UINT32_MAX) fallback = i;
  }
  if (fallback == UINT32_MAX) throw Error(ErrorKind::Vulkan, "no suitable Vulkan memory type");
  return fallback;
}

DeviceMemory allocateMemory(const Device& device, const VkMemoryRequirements& requirements, MemoryUsage usage,
                            uint32_t* chosenType) {
  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = requirements.size;
  info.memoryTypeIndex = findMemoryType(device, requirements.memoryTypeBits, usage);
  if (chosenType) *chosenType = info.memoryTypeIndex;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  FS_VK_CHECK(vkAllocateMemory(device.get(), &info, nullptr, &memory));
  return DeviceMemory(device.get(), memory);
}

}  // namespace facestyler::gpu
