// A VkPipelineCache kept on disk between runs (core/cache_dir.h), one file per
// device and driver build (the header's vendor, device and pipelineCacheUUID
// name it). Read back only when its header is this device's; a corrupt,
// foreign or unreadable file is a note and an empty cache. Written atomically
// when the process is done with it, if the driver's data changed.
//
// (Mesa lavapipe 22.3 keeps no pipelines in a cache: its data is the 32-byte
// header alone, so there it saves nothing. Drivers of real GPUs compile
// pipelines into it.)
#pragma once

#include "core/cache_dir.h"
#include "gpu/device.h"

#include <cstddef>
#include <span>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace facestyler::gpu {

class PipelineCache {
public:
  // `enabled` false: an in-memory cache only (nothing read or written).
  PipelineCache(const Device& device, bool enabled, CacheNote note);
  ~PipelineCache();  // saves
  PipelineCache(const PipelineCache&) = delete;
  PipelineCache& operator=(const PipelineCache&) = delete;

  VkPipelineCache get() const { return cache_; }
  // Bytes of driver data taken from the file at start (0: none was usable).
  size_t loadedBytes() const { return loaded_.size(); }
  // Writes the cache now if its data changed since it was loaded or saved.
  void save();

  // The file name for this device.
  static std::string fileName(const VkPhysicalDeviceProperties& properties);
  // Why `data` cannot seed a cache on a device with `properties`; empty when it can.
  static std::string whyNotUsable(std::span<const std::byte> data, const VkPhysicalDeviceProperties& properties);

private:
  VkDevice device_ = VK_NULL_HANDLE;
  VkPipelineCache cache_ = VK_NULL_HANDLE;
  std::string name_;
  bool enabled_ = false;
  CacheNote note_;
  std::vector<std::byte> loaded_;
};

}  // namespace facestyler::gpu
