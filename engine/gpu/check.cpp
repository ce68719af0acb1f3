#include "gpu/check.h"

#include "core/error.h"

#include <filesystem>
#include <string>

namespace facestyler::gpu {

const char* resultName(VkResult result) {
  switch (result) {
#define FS_CASE(x) \
  case x: return #x;
    FS_CASE(VK_SUCCESS)
    FS_CASE(VK_NOT_READY)
    FS_CASE(VK_TIMEOUT)
    FS_CASE(VK_EVENT_SET)
    FS_CASE(VK_EVENT_RESET)
    FS_CASE(VK_INCOMPLETE)
    FS_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    FS_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    FS_CASE(VK_ERROR_INITIALIZATION_FAILED)
    FS_CASE(VK_ERROR_DEVICE_LOST)
    FS_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    FS_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    FS_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    FS_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    FS_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    FS_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    FS_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    FS_CASE(VK_ERROR_FRAGMENTED_POOL)
    FS_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    FS_CASE(VK_ERROR_SURFACE_LOST_KHR)
    FS_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    FS_CASE(VK_SUBOPTIMAL_KHR)
    FS_CASE(VK_ERROR_OUT_OF_DATE_KHR)
#undef FS_CASE
    default: return "VK_ERROR_(unknown)";
  }
}

void throwVulkanError(VkResult result, const char* call, const char* file, int line) {
  ErrorKind kind = ErrorKind::Vulkan;
  if (result == VK_ERROR_INCOMPATIBLE_DRIVER || result == VK_ERROR_INITIALIZATION_FAILED)
    kind = ErrorKind::NoVulkan;
  else if (result == VK_ERROR_FEATURE_NOT_PRESENT || result == VK_ERROR_EXTENSION_NOT_PRESENT ||
           result == VK_ERROR_LAYER_NOT_PRESENT)
    kind = ErrorKind::MissingFeature;
  std::string callText(call);
  if (const auto paren = callText.find('('); paren != std::string::npos) callText.resize(paren);
  throw Error(kind, callText + " failed with " + resultName(result) + " (" +
                        std::filesystem::path(file).filename().string() + ":" + std::to_string(line) + ")");
}

}  // namespace facestyler::gpu
