// The logical device and its one graphics+compute queue, with the facts about
// the physical device that allocation and tools need.
#pragma once

#include "gpu/physical_device.h"

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

namespace facestyler::gpu {

class Device {
public:
  // Enables Vulkan 1.3 dynamicRendering, synchronization2 and maintenance4.
  Device(const PhysicalDeviceInfo& physical, const std::vector<std::string>& extensions);
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  VkDevice get() const { return device_; }
  VkPhysicalDevice physical() const { return info_.handle; }
  const PhysicalDeviceInfo& info() const { return info_; }
  const VkPhysicalDeviceLimits& limits() const { return info_.properties.limits; }
  VkQueue queue() const { return queue_; }
  uint32_t queueFamily() const { return info_.queueFamily; }
  bool timestampsSupported() const;

  // Blocks until the device is idle (shutdown, tests).
  void waitIdle() const;

private:
  PhysicalDeviceInfo info_;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
};

}  // namespace facestyler::gpu
