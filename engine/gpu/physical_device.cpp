#include "gpu/physical_device.h"

#include "core/error.h"
#include "gpu/check.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>

namespace facestyler::gpu {
namespace {

int typeScore(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
    default: return 0;
  }
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

std::string versionString(uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v));
}

void checkSuitability(PhysicalDeviceInfo& info, const std::vector<std::string>& requiredExtensions,
                      VkSurfaceKHR surface) {
  if (info.properties.apiVersion < VK_API_VERSION_1_3) {
    info.unsuitable = "supports Vulkan " + versionString(info.properties.apiVersion) + ", needs 1.3";
    return;
  }
  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  features.pNext = &f13;
  vkGetPhysicalDeviceFeatures2(info.handle, &features);
  if (!f13.dynamicRendering) {
    info.unsuitable = "lacks the dynamicRendering feature";
    return;
  }
  if (!f13.synchronization2) {
    info.unsuitable = "lacks the synchronization2 feature";
    return;
  }
  if (!f13.maintenance4) {
    info.unsuitable = "lacks the maintenance4 feature";
    return;
  }
  uint32_t count = 0;
  FS_VK_CHECK(vkEnumerateDeviceExtensionProperties(info.handle, nullptr, &count, nullptr));
  std::vector<VkExtensionProperties> extensions(count);
  FS_VK_CHECK(vkEnumerateDeviceExtensionProperties(info.handle, nullptr, &count, extensions.data()));
  for (const std::string& need : requiredExtensions) {
    const bool found = std::any_of(extensions.begin(), extensions.end(), [&](const VkExtensionProperties& e) {
      return need == e.extensionName;
    });
    if (!found) {
      info.unsuitable = "lacks the extension " + need;
      return;
    }
  }
  for (uint32_t i = 0; i < info.queueFamilies.size(); ++i) {
    const VkQueueFlags flags = info.queueFamilies[i].queueFlags;
    if (!(flags & VK_QUEUE_GRAPHICS_BIT) || !(flags & VK_QUEUE_COMPUTE_BIT)) continue;
    if (surface != VK_NULL_HANDLE) {
      VkBool32 present = VK_FALSE;
      FS_VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(info.handle, i, surface, &present));
      if (!present) continue;
    }
    info.queueFamily = i;
    return;
  }
  info.unsuitable = surface != VK_NULL_HANDLE ? "has no graphics queue that can present to the window"
                                              : "has no graphics+compute queue";
}

}  // namespace

const char* deviceTypeName(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU (software)";
    default: return "other";
  }
}

std::string deviceRequestFromEnvironment(const std::string& fallback) {
  if (!fallback.empty()) return fallback;
  const char* v = std::getenv("FACESTYLER_DEVICE");
  return v ? std::string(v) : std::string();
}

std::vector<PhysicalDeviceInfo> enumeratePhysicalDevices(VkInstance instance,
                                                         const std::vector<std::string>& requiredExtensions,
                                                         VkSurfaceKHR surface) {
  uint32_t count = 0;
  FS_VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
  std::vector<VkPhysicalDevice> handles(count);
  if (count) FS_VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, handles.data()));
  std::vector<PhysicalDeviceInfo> devices;
  for (uint32_t i = 0; i < count; ++i) {
    PhysicalDeviceInfo info;
    info.handle = handles[i];
    info.index = i;
    VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    props.pNext = &info.driver;
    vkGetPhysicalDeviceProperties2(handles[i], &props);
    info.driver.pNext = nullptr;
    info.properties = props.properties;
    vkGetPhysicalDeviceMemoryProperties(handles[i], &info.memory);
    uint32_t families = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(handles[i], &families, nullptr);
    info.queueFamilies.resize(families);
    vkGetPhysicalDeviceQueueFamilyProperties(handles[i], &families, info.queueFamilies.data());
    checkSuitability(info, requiredExtensions, surface);
    devices.push_back(std::move(info));
  }
  return devices;
}

PhysicalDeviceInfo selectPhysicalDevice(VkInstance instance, const std::string& request,
                                        const std::vector<std::string>& requiredExtensions, VkSurfaceKHR surface) {
  std::vector<PhysicalDeviceInfo> devices = enumeratePhysicalDevices(instance, requiredExtensions, surface);
  if (devices.empty())
    throw Error(ErrorKind::NoVulkan, "no Vulkan device found; install mesa-vulkan-drivers for lavapipe");

  if (!request.empty()) {
    const bool isIndex = std::all_of(request.begin(), request.end(), [](unsigned char c) { return std::isdigit(c); });
    std::vector<PhysicalDeviceInfo*> matches;
    for (PhysicalDeviceInfo& d : devices) {
      if (isIndex ? std::to_string(d.index) == request
                  : lower(d.properties.deviceName).find(lower(request)) != std::string::npos)
        matches.push_back(&d);
    }
    if (matches.empty()) {
      std::string names;
      for (const PhysicalDeviceInfo& d : devices)
        names += (names.empty() ? "" : ", ") + std::to_string(d.index) + ": " + d.properties.deviceName;
      throw Error(ErrorKind::NoVulkan, "no Vulkan device matches \"" + request + "\" (available: " + names + ")");
    }
    for (PhysicalDeviceInfo* d : matches)
      if (d->unsuitable.empty()) return *d;
    throw Error(ErrorKind::MissingFeature,
                std::string("Vulkan device \"") + matches.front()->properties.deviceName + "\" " +
                    matches.front()->unsuitable);
  }

  const PhysicalDeviceInfo* best = nullptr;
  for (const PhysicalDeviceInfo& d : devices)
    if (d.unsuitable.empty() && (!best || typeScore(d.properties.deviceType) > typeScore(best->properties.deviceType)))
      best = &d;
  if (!best)
    throw Error(ErrorKind::MissingFeature, std::string("no usable Vulkan device: \"") +
                                               devices.front().properties.deviceName + "\" " +
                                               devices.front().unsuitable);
  return *best;
}

}  // namespace facestyler::gpu
