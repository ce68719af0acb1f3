// The GLFW window: the only place that knows about the window system.
#pragma once

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

struct GLFWwindow;

namespace facestyler::viewer {

class Window {
public:
  Window(int width, int height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* handle() const { return window_; }
  bool shouldClose() const;
  void cancelClose();  // the program asks the user first
  void poll() const;
  // Sleeps until an input event arrives or `seconds` pass (an idle editor).
  void waitEvents(double seconds) const;
  void waitWhileMinimized() const;
  VkExtent2D framebufferSize() const;
  void requestSize(int width, int height);
  void setTitle(const std::string& title);

  static std::vector<std::string> requiredInstanceExtensions();
  VkSurfaceKHR createSurface(VkInstance instance) const;

private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace facestyler::viewer
