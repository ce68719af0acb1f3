#include "gpu/device.h"

#include "gpu/check.h"

namespace facestyler::gpu {

Device::Device(const PhysicalDeviceInfo& physical, const std::vector<std::string>& extensions) : info_(physical) {
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueFamilyIndex = info_.queueFamily;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;

  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  f13.dynamicRendering = VK_TRUE;
  f13.synchronization2 = VK_TRUE;
  f13.maintenance4 = VK_TRUE;  // glslang's SPIR-V 1.6 uses LocalSizeId
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  features.pNext = &f13;

  std::vector<const char*> names;
  for (const std::string& e : extensions) names.push_back(e.c_str());

  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.pNext = &features;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queueInfo;
  info.enabledExtensionCount = uint32_t(names.size());
  info.ppEnabledExtensionNames = names.data();
  FS_VK_CHECK(vkCreateDevice(info_.handle, &info, nullptr, &device_));
  vkGetDeviceQueue(device_, info_.queueFamily, 0, &queue_);
}

Device::~Device() {
  if (device_ != VK_NULL_HANDLE) {
    vkDeviceWaitIdle(device_);  // nothing useful can be done with a failure at teardown
    vkDestroyDevice(device_, nullptr);
  }
}

bool Device::timestampsSupported() const {
  return info_.properties.limits.timestampPeriod > 0.0f &&
         info_.queueFamilies[info_.queueFamily].timestampValidBits > 0;
}

void Device::waitIdle() const { FS_VK_CHECK(vkDeviceWaitIdle(device_)); }

}  // namespace facestyler::gpu
