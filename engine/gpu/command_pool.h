// Command pools and the command buffers allocated from them.
#pragma once

#include "gpu/device_handle.h"

namespace facestyler::gpu {

using CommandPool = DeviceHandle<VkCommandPool, vkDestroyCommandPool>;

CommandPool createCommandPool(VkDevice device, uint32_t queueFamily, VkCommandPoolCreateFlags flags = 0);
// A primary command buffer, freed with its pool.
VkCommandBuffer allocateCommandBuffer(VkDevice device, VkCommandPool pool);

void beginOneTime(VkCommandBuffer cmd);
void end(VkCommandBuffer cmd);

// Submits one command buffer with synchronization2.
void submit(VkQueue queue, VkCommandBuffer cmd, VkFence fence, VkSemaphore wait = VK_NULL_HANDLE,
            VkPipelineStageFlags2 waitStage = 0, VkSemaphore signal = VK_NULL_HANDLE);

}  // namespace facestyler::gpu
