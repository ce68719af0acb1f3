// Fences and semaphores.
#pragma once

#include "gpu/device_handle.h"

#include <cstdint>

namespace facestyler::gpu {

using Fence = DeviceHandle<VkFence, vkDestroyFence>;
using Semaphore = DeviceHandle<VkSemaphore, vkDestroySemaphore>;

Fence createFence(VkDevice device, bool signaled);
Semaphore createSemaphore(VkDevice device);

// Waits for the fence; a GPU hang becomes an error, not an endless wait.
void waitFence(VkDevice device, VkFence fence, std::uint64_t timeoutNs = 30'000'000'000ull);

}  // namespace facestyler::gpu
