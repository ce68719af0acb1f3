#include "presenter.h"

#include "gpu/context.h"
#include "window.h"

namespace facestyler::viewer {

Presenter::Presenter(gpu::Context& ctx, VkSurfaceKHR surface, Window& window)
    : ctx_(ctx),
      window_(window),
      swapchain_(std::make_unique<Swapchain>(ctx, surface, window.framebufferSize())),
      frames_(ctx.device(), kInFlight),
      depth_(makeDepth()),
      builtFor_(window.framebufferSize()) {
  for (uint32_t i = 0; i < kInFlight; ++i) imageAvailable_.push_back(gpu::createSemaphore(ctx.vkDevice()));
}

gpu::GpuImage Presenter::makeDepth() const {
  return gpu::GpuImage(ctx_.device(), {swapchain_->extent().width, swapchain_->extent().height, kDepthFormat,
                                       VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT});
}

void Presenter::followWindow() {
  const VkExtent2D size = window_.framebufferSize();
  if (size.width != builtFor_.width || size.height != builtFor_.height) recreate();
}

void Presenter::recreate() {
  frames_.waitAll();
  window_.waitWhileMinimized();
  swapchain_->recreate(window_.framebufferSize());  // waits for the device (the policy: gpu/device.h)
  depth_ = makeDepth();
  builtFor_ = window_.framebufferSize();
}

}  // namespace facestyler::viewer
