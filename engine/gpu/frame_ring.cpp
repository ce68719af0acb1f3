#include "gpu/frame_ring.h"

#include "gpu/check.h"
#include "gpu/device.h"

namespace facestyler::gpu {

FrameRing::FrameRing(const Device& device, uint32_t framesInFlight) : device_(device), frames_(framesInFlight) {
  for (Frame& f : frames_) {
    f.pool = createCommandPool(device.get(), device.queueFamily(), VK_COMMAND_POOL_CREATE_TRANSIENT_BIT);
    f.cmd = allocateCommandBuffer(device.get(), f.pool.get());
    f.fence = createFence(device.get(), false);
  }
  current_ = framesInFlight - 1;
}

FrameRing::~FrameRing() {
  try {
    waitAll();
  } catch (...) {
    // Teardown cannot report; the device is destroyed next anyway.
  }
}

VkCommandBuffer FrameRing::begin() {
  current_ = (current_ + 1) % uint32_t(frames_.size());
  Frame& f = frames_[current_];
  if (f.submitted) {
    waitFence(device_.get(), f.fence.get());
    VkFence fence = f.fence.get();
    FS_VK_CHECK(vkResetFences(device_.get(), 1, &fence));
    f.submitted = false;
  }
  FS_VK_CHECK(vkResetCommandPool(device_.get(), f.pool.get(), 0));
  beginOneTime(f.cmd);
  return f.cmd;
}

void FrameRing::submit(VkSemaphore wait, VkPipelineStageFlags2 waitStage, VkSemaphore signal) {
  Frame& f = frames_[current_];
  end(f.cmd);
  gpu::submit(device_.queue(), f.cmd, f.fence.get(), wait, waitStage, signal);
  f.submitted = true;
  ++frameNumber_;
}

void FrameRing::waitAll() {
  for (uint32_t i = 0; i < frames_.size(); ++i) {
    Frame& f = frames_[i];
    if (!f.submitted) continue;
    waitFence(device_.get(), f.fence.get());
    VkFence fence = f.fence.get();
    FS_VK_CHECK(vkResetFences(device_.get(), 1, &fence));
    f.submitted = false;
  }
}

}  // namespace facestyler::gpu
