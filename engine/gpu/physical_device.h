// Physical-device selection. A real GPU wins over a software rasterizer
// (lavapipe) when both are present; a request (a device index or a case-
// insensitive part of its name, from --device or FACESTYLER_DEVICE) overrides.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

namespace facestyler::gpu {

struct PhysicalDeviceInfo {
  VkPhysicalDevice handle = VK_NULL_HANDLE;
  uint32_t index = 0;
  VkPhysicalDeviceProperties properties{};
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceMemoryProperties memory{};
  std::vector<VkQueueFamilyProperties> queueFamilies;
  // Why this device cannot be used; empty when it can.
  std::string unsuitable;
  uint32_t queueFamily = UINT32_MAX;  // graphics + compute (+ present) family
};

// Every device the loader reports, with suitability filled in.
// `surface` (optional) adds a presentation requirement.
std::vector<PhysicalDeviceInfo> enumeratePhysicalDevices(VkInstance instance,
                                                         const std::vector<std::string>& requiredExtensions,
                                                         VkSurfaceKHR surface = VK_NULL_HANDLE);

// The requested device, or the best suitable one. Throws Error(NoVulkan) when
// there is none and Error(MissingFeature) when the requested one lacks a need.
PhysicalDeviceInfo selectPhysicalDevice(VkInstance instance, const std::string& request,
                                        const std::vector<std::string>& requiredExtensions,
                                        VkSurfaceKHR surface = VK_NULL_HANDLE);

// The request from FACESTYLER_DEVICE, or `fallback` if unset.
std::string deviceRequestFromEnvironment(const std::string& fallback = {});

const char* deviceTypeName(VkPhysicalDeviceType type);

}  // namespace facestyler::gpu
