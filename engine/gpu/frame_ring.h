// Frames in flight: each slot owns a command pool, a command buffer and a
// fence. begin() waits for the slot's previous use, runs its deferred
// destructions, and hands back a command buffer to record.
#pragma once

#include "gpu/command_pool.h"
#include "gpu/deletion_queue.h"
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

  // Waits for this slot's last submission, collects its deletions, begins recording.
  VkCommandBuffer begin();
  // Ends recording and submits; signals the slot's fence.
  void submit(VkSemaphore wait = VK_NULL_HANDLE, VkPipelineStageFlags2 waitStage = 0,
              VkSemaphore signal = VK_NULL_HANDLE);
  // Waits for every slot.
  void waitAll();

  uint32_t slot() const { return current_; }
  uint32_t framesInFlight() const { return uint32_t(frames_.size()); }
  uint64_t frameNumber() const { return frameNumber_; }
  DeletionQueue& deletions() { return deletions_; }
  // Defers destruction until the current slot's work is done.
  template <typename T>
  void retire(T&& object) {
    deletions_.deferObject(current_, std::forward<T>(object));
  }

private:
  struct Frame {
    CommandPool pool;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    Fence fence;
    bool submitted = false;
  };
  const Device& device_;
  std::vector<Frame> frames_;
  DeletionQueue deletions_;
  uint32_t current_ = 0;
  uint64_t frameNumber_ = 0;
};

}  // namespace facestyler::gpu
