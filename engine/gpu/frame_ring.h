// Frames in flight: each slot owns a command pool, a command buffer and a
// fence. begin() waits for the slot's previous use and hands back a command
// buffer to record. (Objects a frame may still use are replaced after
// Device::waitIdle(): the one destruction policy, see gpu/device.h.)
#pragma once

#include "gpu/command_pool.h"
#include "gpu/sync.h"

#include <vector>

namespace facestyler::gpu {

class Device;

class FrameRing {
public:
  FrameRing(const Device& device, uint32_t framesInFlight = 2);
  ~FrameRing();
  FrameRing(const FrameRing&) = delete;
  FrameRing& operator=(const FrameRing&) = delete;

  // Waits for this slot's last submission, then begins recording its command buffer.
  VkCommandBuffer begin();
  // Ends recording and submits; signals the slot's fence.
  void submit(VkSemaphore wait = VK_NULL_HANDLE, VkPipelineStageFlags2 waitStage = 0,
              VkSemaphore signal = VK_NULL_HANDLE);
  // Waits for every slot.
  void waitAll();

  uint32_t slot() const { return current_; }
  uint32_t framesInFlight() const { return uint32_t(frames_.size()); }
  uint64_t frameNumber() const { return frameNumber_; }

private:
  struct Frame {
    CommandPool pool;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    Fence fence;
    bool submitted = false;
  };
  const Device& device_;
  std::vector<Frame> frames_;
  uint32_t current_ = 0;
  uint64_t frameNumber_ = 0;
};

}  // namespace facestyler::gpu
