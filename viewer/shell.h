// The window programs' shell (the viewer, the editor and the window bench):
// the window, the Vulkan instance and the window's surface, the context (a
// device that presents to it) and the presenter, made and destroyed in that
// order, and the frame loop's one step: acquire, record, present, re-create
// the swapchain when it is out of date.
#pragma once

#include "core/cache_dir.h"
#include "gpu/barrier.h"
#include "gpu/context.h"
#include "gpu/instance.h"
#include "gpu/readback.h"
#include "gpu/render_pass.h"
#include "presenter.h"
#include "surface.h"
#include "window.h"

#include <functional>
#include <optional>
#include <string>

namespace facestyler::viewer {

struct ShellOptions {
  int width = 1280, height = 720;
  std::string title = "Face Styler";
  std::string device;  // index or part of the name
  bool validation = false;
  CacheNote note;  // the pipeline cache's notes
};

// One frame being recorded: its command buffer (begun), the frame-in-flight
// slot, and the acquired swapchain image as a colour attachment whose state
// the recording keeps current.
struct ShellFrame {
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  uint32_t slot = 0;
  uint32_t image = 0;
  VkExtent2D extent{};
  gpu::Attachment color;
  std::string screenshot;  // set while recording: this frame is saved there once done
};

class WindowShell {
public:
  explicit WindowShell(const ShellOptions& options);
  ~WindowShell();
  WindowShell(const WindowShell&) = delete;
  WindowShell& operator=(const WindowShell&) = delete;

  Window& window() { return window_; }
  gpu::Instance& instance() { return instance_; }
  gpu::Context& context() { return context_; }
  Presenter& presenter() { return presenter_; }
  Swapchain& swapchain() { return presenter_.swapchain(); }

  // One frame: begins the slot's commands and acquires an image; `record`
  // records into it (ending outside any pass); the image goes to present, the
  // commands are submitted and the image presented. A frame given a
  // screenshot name is read back and saved as a PNG after its submission.
  // False when no image could be acquired (the swapchain was re-created and
  // nothing was recorded). The swapchain is re-created whenever presentation
  // says it is out of date.
  bool frame(const std::function<void(ShellFrame&)>& record);

  // The frames in flight, then the device, idle (before reading results or exiting).
  void waitIdle();

private:
  Window window_;
  gpu::Instance instance_;
  Surface surface_;
  gpu::Context context_;
  Presenter presenter_;
};

}  // namespace facestyler::viewer
