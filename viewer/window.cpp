#include "window.h"

#include "core/error.h"
#include "gpu/check.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

namespace facestyler::viewer {

Window::Window(int width, int height, const std::string& title) {
  if (!glfwInit()) throw Error(ErrorKind::NoVulkan, "cannot initialise GLFW (is there a display? try xvfb-run)");
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    throw Error(ErrorKind::NoVulkan, "GLFW found no Vulkan loader");
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw Error(ErrorKind::NoVulkan, "cannot create a window");
  }
}

Window::~Window() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }
void Window::cancelClose() { glfwSetWindowShouldClose(window_, GLFW_FALSE); }
void Window::poll() const { glfwPollEvents(); }
void Window::waitEvents(double seconds) const { glfwWaitEventsTimeout(seconds); }

void Window::waitWhileMinimized() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  while ((w == 0 || h == 0) && !glfwWindowShouldClose(window_)) {
    glfwWaitEventsTimeout(0.1);
    glfwGetFramebufferSize(window_, &w, &h);
  }
}

VkExtent2D Window::framebufferSize() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {uint32_t(w), uint32_t(h)};
}

void Window::requestSize(int width, int height) { glfwSetWindowSize(window_, width, height); }

std::vector<std::string> Window::requiredInstanceExtensions() {
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  std::vector<std::string> out;
  for (uint32_t i = 0; i < count; ++i) out.emplace_back(names[i]);
  return out;
}

void Window::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

VkSurfaceKHR Window::createSurface(VkInstance instance) const {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  FS_VK_CHECK(glfwCreateWindowSurface(instance, window_, nullptr, &surface));
  return surface;
}

}  // namespace facestyler::viewer
