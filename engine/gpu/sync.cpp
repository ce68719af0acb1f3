#include "gpu/sync.h"

#include "core/error.h"
#include "gpu/check.h"

namespace facestyler::gpu {

Fence createFence(VkDevice device, bool signaled) {
  VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  info.flags = signaled ? VK_FENCE_CREATE_SIGNALED_BIT : 0;
  VkFence fence = VK_NULL_HANDLE;
  FS_VK_CHECK(vkCreateFence(device, &info, nullptr, &fence));
  return Fence(device, fence);
}

Semaphore createSemaphore(VkDevice device) {
  VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore semaphore = VK_NULL_HANDLE;
  FS_VK_CHECK(vkCreateSemaphore(device, &info, nullptr, &semaphore));
  return Semaphore(device, semaphore);
}

void waitFence(VkDevice device, VkFence fence, std::uint64_t timeoutNs) {
  const VkResult r = vkWaitForFences(device, 1, &fence, VK_TRUE, timeoutNs);
  if (r == VK_TIMEOUT) throw Error(ErrorKind::Vulkan, "GPU did not finish within the time limit (fence timeout)");
  FS_VK_CHECK(r);
}

}  // namespace facestyler::gpu
