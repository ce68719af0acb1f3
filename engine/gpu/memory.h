// Device memory: one dedicated allocation per buffer or image. The engine owns
// a handful of large resources (photos, face map, meshes), so a sub-allocator
// would buy nothing here.
#pragma once

#include "gpu/device_handle.h"

#include <cstdint>

namespace facestyler::gpu {

class Device;

using DeviceMemory = DeviceHandle<VkDeviceMemory, vkFreeMemory>;

enum class MemoryUsage {
  DeviceLocal,  // GPU only
  Upload,       // host-visible, coherent: staging and per-frame data
  Readback,     // host-visible, cached if available: GPU -> CPU copies
};

// Index of a memory type allowed by `typeBits` that fits `usage`.
// Throws Error(Vulkan) when there is none.
uint32_t findMemoryType(const Device& device, uint32_t typeBits, MemoryUsage usage);

DeviceMemory allocateMemory(const Device& device, const VkMemoryRequirements& requirements, MemoryUsage usage,
                            uint32_t* chosenType = nullptr);

}  // namespace facestyler::gpu
