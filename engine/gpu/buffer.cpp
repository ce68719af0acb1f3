#include "gpu/buffer.h"

#include "core/error.h"
#include "gpu/check.h"
#include "gpu/device.h"

#include <cstring>
#include <utility>

namespace facestyler::gpu {

Buffer::Buffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUsage memoryUsage)
    : size_(size) {
  if (size == 0) throw Error(ErrorKind::InvalidInput, "cannot create an empty Vulkan buffer");
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  FS_VK_CHECK(vkCreateBuffer(device.get(), &info, nullptr, &buffer));
  buffer_ = DeviceHandle<VkBuffer, vkDestroyBuffer>(device.get(), buffer);

  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(device.get(), buffer, &req);
  uint32_t type = 0;
  memory_ = allocateMemory(device, req, memoryUsage, &type);
  FS_VK_CHECK(vkBindBufferMemory(device.get(), buffer, memory_.get(), 0));
  if (memoryUsage != MemoryUsage::DeviceLocal) {
    coherent_ = device.info().memory.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    void* ptr = nullptr;
    FS_VK_CHECK(vkMapMemory(device.get(), memory_.get(), 0, VK_WHOLE_SIZE, 0, &ptr));
    mapped_ = static_cast<std::byte*>(ptr);
  }
}

Buffer::~Buffer() { unmap(); }

Buffer::Buffer(Buffer&& other) noexcept
    : buffer_(std::move(other.buffer_)),
      memory_(std::move(other.memory_)),
      size_(std::exchange(other.size_, 0)),
      mapped_(std::exchange(other.mapped_, nullptr)),
      coherent_(other.coherent_) {}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
  if (this != &other) {
    unmap();
    buffer_ = std::move(other.buffer_);
    memory_ = std::move(other.memory_);
    size_ = std::exchange(other.size_, 0);
    mapped_ = std::exchange(other.mapped_, nullptr);
    coherent_ = other.coherent_;
  }
  return *this;
}

void Buffer::unmap() {
  if (mapped_ && memory_) vkUnmapMemory(memory_.device(), memory_.get());
  mapped_ = nullptr;
}

void Buffer::write(std::span<const std::byte> bytes, VkDeviceSize offset) {
  if (!mapped_) throw Error(ErrorKind::InvalidInput, "buffer is not host-visible");
  if (offset + bytes.size() > size_) throw Error(ErrorKind::InvalidInput, "buffer write out of range");
  std::memcpy(mapped_ + offset, bytes.data(), bytes.size());
}

void Buffer::invalidate() const {
  if (!mapped_ || coherent_) return;
  VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
  range.memory = memory_.get();
  range.offset = 0;
  range.size = VK_WHOLE_SIZE;
  FS_VK_CHECK(vkInvalidateMappedMemoryRanges(memory_.device(), 1, &range));
}

}  // namespace facestyler::gpu
