// Frames to the window: the swapchain, a depth image of its size, the frames
// in flight and their image-available semaphores, re-created together when
// the window's size changes or presentation reports the swapchain out of date.
#pragma once

#include "gpu/frame_ring.h"
#include "gpu/gpu_image.h"
#include "gpu/sync.h"
#include "swapchain.h"

#include <memory>
#include <vector>

namespace facestyler::gpu {
class Context;
}

namespace facestyler::viewer {

class Window;

class Presenter {
public:
  static constexpr uint32_t kInFlight = 2;
  static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

  Presenter(gpu::Context& ctx, VkSurfaceKHR surface, Window& window);

  // Re-creates if the window's size changed since the last build.
  void followWindow();
  // Waits for the frames in flight and the window to be visible, rebuilds.
  void recreate();

  Swapchain& swapchain() { return *swapchain_; }
  gpu::FrameRing& frames() { return frames_; }
  std::vector<gpu::Semaphore>& imageAvailable() { return imageAvailable_; }
  const gpu::GpuImage& depth() const { return depth_; }

private:
  gpu::GpuImage makeDepth() const;
  gpu::Context& ctx_;
  Window& window_;
  std::unique_ptr<Swapchain> swapchain_;
  gpu::FrameRing frames_;
  std::vector<gpu::Semaphore> imageAvailable_;
  gpu::GpuImage depth_;
  VkExtent2D builtFor_{};
};

}  // namespace facestyler::viewer
