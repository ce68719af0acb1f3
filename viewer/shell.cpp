#include "shell.h"

#include "image/image_io.h"

#include <cstdio>

namespace facestyler::viewer {
namespace {

gpu::ContextOptions contextOptions(const ShellOptions& o, VkSurfaceKHR surface) {
  gpu::ContextOptions c;
  c.device = o.device;
  c.deviceExtensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
  c.presentTo = surface;
  c.note = o.note;
  return c;
}

}  // namespace

WindowShell::WindowShell(const ShellOptions& options)
    : window_(options.width, options.height, options.title),
      instance_(gpu::instanceOptionsFromEnvironment({options.validation, false, Window::requiredInstanceExtensions()})),
      surface_(instance_.get(), window_),
      context_(instance_, contextOptions(options, surface_.get())),
      presenter_(context_, surface_.get(), window_) {
  context_.validationLog().setEcho(true);  // each message as it comes; the exit code counts them
}

WindowShell::~WindowShell() = default;

bool WindowShell::frame(const std::function<void(ShellFrame&)>& record) {
  gpu::FrameRing& frames = presenter_.frames();
  ShellFrame f;
  f.cmd = frames.begin();
  f.slot = frames.slot();
  const VkSemaphore available = presenter_.imageAvailable()[f.slot].get();
  Swapchain& chain = presenter_.swapchain();
  const std::optional<uint32_t> image = chain.acquire(available);
  if (!image) {
    gpu::end(f.cmd);
    presenter_.recreate();
    return false;
  }
  gpu::ImageState colorState = gpu::state::Undefined;
  f.image = *image;
  f.extent = chain.extent();
  f.color = {chain.image(*image), chain.view(*image), &colorState};
  record(f);
  const gpu::ReadbackImage presented(chain.image(*image), VK_IMAGE_ASPECT_COLOR_BIT, f.extent.width, f.extent.height,
                                     chain.format());
  std::optional<gpu::Buffer> shot;
  if (!f.screenshot.empty()) {
    shot = gpu::createReadbackBuffer(context_.device(), presented);
    gpu::recordReadback(f.cmd, presented, colorState, *shot);
  }
  gpu::imageBarrier(f.cmd, chain.image(*image), VK_IMAGE_ASPECT_COLOR_BIT, colorState, gpu::state::Present);
  frames.submit(available, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, chain.renderFinished(*image));
  if (shot) {
    frames.waitAll();
    saveImage(f.screenshot, gpu::unpackImage8(*shot, presented));
    std::printf("screenshot: %s\n", f.screenshot.c_str());
  }
  if (!chain.present(*image)) presenter_.recreate();
  return true;
}

void WindowShell::waitIdle() {
  presenter_.frames().waitAll();
  context_.device().waitIdle();
}

}  // namespace facestyler::viewer
