// The viewer's keyboard and mouse, read once a frame into plain actions: the
// playback and camera keys, the orbit drag and zoom wheel, and the line the
// user types for the head to say (Enter opens it, Enter speaks, Esc cancels).
#pragma once

#include <optional>
#include <string>

struct GLFWwindow;

namespace facestyler::viewer {

class Window;

struct Actions {
  bool quit = false;
  bool togglePause = false, toggleLoop = false, toggleTextured = false, toggleEnvironment = false;
  bool nextLight = false;  // I: the photograph's light, a studio's, none
  bool resetCamera = false, screenshot = false;
  int step = 0;                              // single frames, -1 / +1
  double speedFactor = 1.0;                  // x1.25 or /1.25
  float blurDelta = 0.0f;                    // pixels
  float orbitYaw = 0.0f, orbitPitch = 0.0f;  // radians dragged this frame
  double zoomSteps = 0.0;                    // wheel clicks
  std::optional<std::string> say;            // a typed line, finished with Enter
};

class Controls {
public:
  explicit Controls(Window& window);  // installs the wheel and text callbacks
  Controls(const Controls&) = delete;
  Controls& operator=(const Controls&) = delete;

  Actions poll();
  bool typing() const { return typing_; }
  const std::string& typed() const { return typed_; }

private:
  bool pressed(int key);
  Window& window_;
  bool keyDown_[512] = {};
  bool dragging_ = false;
  double lastX_ = 0, lastY_ = 0;
  double scroll_ = 0;
  bool typing_ = false;
  std::string typed_;
  static void onScroll(::GLFWwindow* w, double dx, double dy);
  static void onChar(::GLFWwindow* w, unsigned int codepoint);
};

}  // namespace facestyler::viewer
