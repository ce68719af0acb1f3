#include "gpu/command_pool.h"

#include "gpu/check.h"

namespace facestyler::gpu {

CommandPool createCommandPool(VkDevice device, uint32_t queueFamily, VkCommandPoolCreateFlags flags) {
  VkCommandPoolCreateInfo info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  info.flags = flags;
  info.queueFamilyIndex = queueFamily;
  VkCommandPool pool = VK_NULL_HANDLE;
  FS_VK_CHECK(vkCreateCommandPool(device, &info, nullptr, &pool));
  return CommandPool(device, pool);
}

VkCommandBuffer allocateCommandBuffer(VkDevice device, VkCommandPool pool) {
  VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  info.commandPool = pool;
  info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  info.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  FS_VK_CHECK(vkAllocateCommandBuffers(device, &info, &cmd));
  return cmd;
}

void beginOneTime(VkCommandBuffer cmd) {
  VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  FS_VK_CHECK(vkBeginCommandBuffer(cmd, &info));
}

void end(VkCommandBuffer cmd) { FS_VK_CHECK(vkEndCommandBuffer(cmd)); }

void submit(VkQueue queue, VkCommandBuffer cmd, VkFence fence, VkSemaphore wait, VkPipelineStageFlags2 waitStage,
            VkSemaphore signal) {
  VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmdInfo.commandBuffer = cmd;
  VkSemaphoreSubmitInfo waitInfo{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  waitInfo.semaphore = wait;
  waitInfo.stageMask = waitStage;
  VkSemaphoreSubmitInfo signalInfo{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signalInfo.semaphore = signal;
  signalInfo.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkSubmitInfo2 info{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  info.commandBufferInfoCount = 1;
  info.pCommandBufferInfos = &cmdInfo;
  if (wait != VK_NULL_HANDLE) {
    info.waitSemaphoreInfoCount = 1;
    info.pWaitSemaphoreInfos = &waitInfo;
  }
  if (signal != VK_NULL_HANDLE) {
    info.signalSemaphoreInfoCount = 1;
    info.pSignalSemaphoreInfos = &signalInfo;
  }
  FS_VK_CHECK(vkQueueSubmit2(queue, 1, &info, fence));
}

}  // namespace facestyler::gpu
