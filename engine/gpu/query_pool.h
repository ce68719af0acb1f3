// Timestamp queries for GPU timings (bench, bake).
#pragma once

#include "gpu/device_handle.h"

#include <optional>

namespace facestyler::gpu {

class Device;

class TimestampPool {
public:
  TimestampPool() = default;
  // `count` timestamps; does nothing useful where timestamps are unsupported.
  TimestampPool(const Device& device, uint32_t count);

  bool supported() const { return bool(pool_); }
  void reset(VkCommandBuffer cmd);
  void write(VkCommandBuffer cmd, uint32_t index, VkPipelineStageFlags2 stage);
  // Milliseconds between two written timestamps, once the work has completed.
  std::optional<double> elapsedMs(uint32_t first, uint32_t second) const;

private:
  DeviceHandle<VkQueryPool, vkDestroyQueryPool> pool_;
  uint32_t count_ = 0;
  double periodNs_ = 1.0;
};

}  // namespace facestyler::gpu
