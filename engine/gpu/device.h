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

  // Blocks until the device is idle. The engine's one policy for destroying
  // GPU objects that recorded frames may still use: an object is replaced or
  // destroyed only after waitIdle(). Replacements happen on rare events only
  // (a new environment image or viewport size, a new face map, a new head in
  // the C API, a swapchain re-created, shutdown), never per frame, so the
  // stall costs one frame at most; per-frame data (FAP values, uniforms)
  // lives in one buffer per frame in flight and is never destroyed while
  // playing. No deferred-deletion queue: one rule, nothing to forget to drain.
  void waitIdle() const;

private:
  PhysicalDeviceInfo info_;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
};

}  // namespace facestyler::gpu
