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
    FS_CASE(VK_ERROR_UNKNOWN)
    FS_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
    FS_CASE(VK_ERROR_FRAGMENTATION)
    FS_CASE(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
    FS_CASE(VK_PIPELINE_COMPILE_REQUIRED)
    FS_CASE(VK_ERROR_INCOMPATIBLE_DISPLAY_KHR)
    FS_CASE(VK_ERROR_VALIDATION_FAILED_EXT)
    FS_CASE(VK_ERROR_INVALID_SHADER_NV)
    FS_CASE(VK_ERROR_IMAGE_USAGE_NOT_SUPPORTED_KHR)
    FS_CASE(VK_ERROR_VIDEO_PICTURE_LAYOUT_NOT_SUPPORTED_KHR)
    FS_CASE(VK_ERROR_VIDEO_PROFILE_OPERATION_NOT_SUPPORTED_KHR)
    FS_CASE(VK_ERROR_VIDEO_PROFILE_FORMAT_NOT_SUPPORTED_KHR)
    FS_CASE(VK_ERROR_VIDEO_PROFILE_CODEC_NOT_SUPPORTED_KHR)
    FS_CASE(VK_ERROR_VIDEO_STD_VERSION_NOT_SUPPORTED_KHR)
    FS_CASE(VK_ERROR_INVALID_DRM_FORMAT_MODIFIER_PLANE_LAYOUT_EXT)
    FS_CASE(VK_ERROR_NOT_PERMITTED_KHR)
    FS_CASE(VK_ERROR_FULL_SCREEN_EXCLUSIVE_MODE_LOST_EXT)
    FS_CASE(VK_THREAD_IDLE_KHR)
    FS_CASE(VK_THREAD_DONE_KHR)
    FS_CASE(VK_OPERATION_DEFERRED_KHR)
    FS_CASE(VK_OPERATION_NOT_DEFERRED_KHR)
    FS_CASE(VK_ERROR_COMPRESSION_EXHAUSTED_EXT)
#undef FS_CASE
    default: return nullptr;
  }
}

std::string resultText(VkResult result) {
  if (const char* name = resultName(result)) return name;
  return "VkResult " + std::to_string(int(result));  // newer than this build's headers
}

void throwVulkanError(VkResult result, const char* call, const char* file, int line) {
  ErrorKind kind = ErrorKind::Vulkan;
  if (result == VK_ERROR_INCOMPATIBLE_DRIVER || result == VK_ERROR_INITIALIZATION_FAILED) kind = ErrorKind::NoVulkan;
  else if (result == VK_ERROR_FEATURE_NOT_PRESENT || result == VK_ERROR_EXTENSION_NOT_PRESENT ||
           result == VK_ERROR_LAYER_NOT_PRESENT)
    kind = ErrorKind::MissingFeature;
  std::string callText(call);
  if (const auto paren = callText.find('('); paren != std::string::npos) callText.resize(paren);
  throw Error(kind, callText + " failed with " + resultText(result) + " (" +
                        std::filesystem::path(file).filename().string() + ":" + std::to_string(line) + ")");
}

}  // namespace facestyler::gpu
