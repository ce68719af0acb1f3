// Every VkResult is checked. FS_VK_CHECK names the call, file and line in the
// typed facestyler::Error it throws; nothing drops a result silently.
#pragma once

#include <vulkan/vulkan.h>

#include <string>

namespace facestyler::gpu {

// VK_SUCCESS, VK_ERROR_DEVICE_LOST, ... (every code of this build's Vulkan
// headers, 1.3); nullptr for one newer than them.
const char* resultName(VkResult result);
// The name, or "VkResult <number>" for a code newer than the headers.
std::string resultText(VkResult result);

[[noreturn]] void throwVulkanError(VkResult result, const char* call, const char* file, int line);

}  // namespace facestyler::gpu

#define FS_VK_CHECK(call)                                                                                           \
  do {                                                                                                              \
    const VkResult fs_vk_result_ = (call);                                                                          \
    if (fs_vk_result_ != VK_SUCCESS) ::facestyler::gpu::throwVulkanError(fs_vk_result_, #call, __FILE__, __LINE__); \
  } while (0)
