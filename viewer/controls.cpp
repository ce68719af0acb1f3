#include "controls.h"

#include "window.h"

#include <GLFW/glfw3.h>

namespace facestyler::viewer {

namespace {

constexpr size_t kMaxTyped = 2000;  // bytes of a typed line

void appendUtf8(std::string& s, unsigned int c) {
  if (c < 0x80) {
    s += char(c);
  } else if (c < 0x800) {
    s += {char(0xC0 | (c >> 6)), char(0x80 | (c & 0x3F))};
  } else if (c < 0x10000) {
    s += {char(0xE0 | (c >> 12)), char(0x80 | ((c >> 6) & 0x3F)), char(0x80 | (c & 0x3F))};
  } else {
    s += {char(0xF0 | (c >> 18)), char(0x80 | ((c >> 12) & 0x3F)), char(0x80 | ((c >> 6) & 0x3F)),
          char(0x80 | (c & 0x3F))};
  }
}

void eraseLastCodePoint(std::string& s) {
  while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xC0) == 0x80) s.pop_back();  // continuation bytes
  if (!s.empty()) s.pop_back();                                                              // its first byte
}

}  // namespace

static_assert(GLFW_KEY_LAST < 512, "Controls::keyDown_ holds every GLFW key");

Controls::Controls(Window& window) : window_(window) {
  glfwSetWindowUserPointer(window.handle(), this);
  glfwSetScrollCallback(window.handle(), &Controls::onScroll);
  glfwSetCharCallback(window.handle(), &Controls::onChar);
}

void Controls::onScroll(GLFWwindow* w, double, double dy) {
  static_cast<Controls*>(glfwGetWindowUserPointer(w))->scroll_ += dy;
}

void Controls::onChar(GLFWwindow* w, unsigned int codepoint) {
  auto* self = static_cast<Controls*>(glfwGetWindowUserPointer(w));
  if (self->typing_ && self->typed_.size() < kMaxTyped) appendUtf8(self->typed_, codepoint);
}

bool Controls::pressed(int key) {
  const bool down = glfwGetKey(window_.handle(), key) == GLFW_PRESS;
  const bool edge = down && !keyDown_[key];
  keyDown_[key] = down;
  return edge;
}

Actions Controls::poll() {
  Actions a;
  if (typing_) {  // a line to say: only Enter, Backspace and Esc act
    if (pressed(GLFW_KEY_ENTER) || pressed(GLFW_KEY_KP_ENTER)) {
      typing_ = false;
      if (typed_.find_first_not_of(" \t") != std::string::npos) a.say = typed_;
    } else if (pressed(GLFW_KEY_ESCAPE)) {
      typing_ = false;
    } else if (pressed(GLFW_KEY_BACKSPACE)) {
      eraseLastCodePoint(typed_);
    }
  } else {
    if (pressed(GLFW_KEY_ENTER) || pressed(GLFW_KEY_KP_ENTER)) {
      typing_ = true;
      typed_.clear();
    }
    a.quit = pressed(GLFW_KEY_ESCAPE);
    a.togglePause = pressed(GLFW_KEY_SPACE);
    a.step = (pressed(GLFW_KEY_RIGHT) ? 1 : 0) - (pressed(GLFW_KEY_LEFT) ? 1 : 0);
    if (pressed(GLFW_KEY_EQUAL) || pressed(GLFW_KEY_KP_ADD)) a.speedFactor *= 1.25;
    if (pressed(GLFW_KEY_MINUS) || pressed(GLFW_KEY_KP_SUBTRACT)) a.speedFactor /= 1.25;
    a.toggleLoop = pressed(GLFW_KEY_L);
    a.toggleTextured = pressed(GLFW_KEY_T);
    a.toggleEnvironment = pressed(GLFW_KEY_E);
    a.nextLight = pressed(GLFW_KEY_I);
    if (pressed(GLFW_KEY_B))
      a.blurDelta = glfwGetKey(window_.handle(), GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ? -2.0f : 2.0f;
    a.resetCamera = pressed(GLFW_KEY_R);
    a.screenshot = pressed(GLFW_KEY_S);
  }
  double x = 0, y = 0;
  glfwGetCursorPos(window_.handle(), &x, &y);
  const bool down = glfwGetMouseButton(window_.handle(), GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  if (down && dragging_) {
    a.orbitYaw = -float(x - lastX_) * 0.01f;
    a.orbitPitch = float(y - lastY_) * 0.01f;
  }
  dragging_ = down;
  lastX_ = x;
  lastY_ = y;
  a.zoomSteps = scroll_;
  scroll_ = 0.0;
  return a;
}

}  // namespace facestyler::viewer
