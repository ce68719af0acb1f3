// A VkBuffer with its own memory; host-visible buffers stay mapped.
#pragma once

#include "gpu/device_handle.h"
#include "gpu/memory.h"

#include <cstddef>
#include <span>

namespace facestyler::gpu {

class Buffer {
public:
  Buffer() = default;
  Buffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUsage memoryUsage);
  ~Buffer();
  Buffer(Buffer&&) noexcept;
  Buffer& operator=(Buffer&&) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  VkBuffer get() const { return buffer_.get(); }
  VkDeviceSize size() const { return size_; }
  explicit operator bool() const { return bool(buffer_); }

  // Host pointer (Upload / Readback memory only; nullptr otherwise).
  std::byte* mapped() const { return mapped_; }
  // Copies bytes in at `offset` (Upload memory).
  void write(std::span<const std::byte> bytes, VkDeviceSize offset = 0);
  // Makes GPU writes visible to the host (needed for non-coherent memory).
  void invalidate() const;

private:
  void unmap();
  DeviceHandle<VkBuffer, vkDestroyBuffer> buffer_;
  DeviceMemory memory_;
  VkDeviceSize size_ = 0;
  std::byte* mapped_ = nullptr;
  bool coherent_ = true;
};

}  // namespace facestyler::gpu
