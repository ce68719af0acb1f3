// The window's presentation surface, owned by the window shell (shell.h):
// made on the shell's instance before the device is chosen (the device must
// present to it), destroyed after the swapchain and the GPU context, before
// the instance.
#pragma once

#include <vulkan/vulkan.h>

namespace facestyler::viewer {

class Window;

class Surface {
public:
  Surface(VkInstance instance, const Window& window);
  ~Surface();
  Surface(const Surface&) = delete;
  Surface& operator=(const Surface&) = delete;
  VkSurfaceKHR get() const { return surface_; }

private:
  VkInstance instance_;
  VkSurfaceKHR surface_;
};

}  // namespace facestyler::viewer
