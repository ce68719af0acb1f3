// Every VkResult is checked. FS_VK_CHECK names the call, file and line in the
// typed facestyler::Error it throws; nothing drops a result silently.
#pragma once

#include <vulkan/vulkan.h>

namespace facestyler::gpu {

const char* resultName(VkResult result);

[[noreturn]] void throwVulkanError(VkResult result, const char* call, const char* file, int line);

}  // namespace facestyler::gpu

#define FS_VK_CHECK(call)                                                            \
  do {                                                                               \
    const VkResult fs_vk_result_ = (call);                                           \
    if (fs_vk_result_ != VK_SUCCESS)                                                 \
      ::facestyler::gpu::throwVulkanError(fs_vk_result_, #call, __FILE__, __LINE__); \
  } while (0)
