// The headless scene's options that `play` and `say` share: the environment,
// its blur, and the camera (zoom, yaw, pitch).
#pragma once

#include "render/talking_head.h"

#include <CLI/CLI.hpp>
#include <glm/trigonometric.hpp>

#include <string>

namespace facestyler::cli {

struct SceneArgs {
  std::string environment;
  float blur = 8.0f;
  float zoom = 1.0f;
  // Degrees: the camera turned towards the person's left, and from above (default: the player's camera).
  float yaw = glm::degrees(OrbitCamera{}.yaw), pitch = glm::degrees(OrbitCamera{}.pitch);
};

void addSceneOptions(CLI::App* sub, SceneArgs& a);
// Loads the environment (an Error naming the file if it cannot be read) and sets the camera.
void applySceneArgs(TalkingHead& scene, const SceneArgs& a);

}  // namespace facestyler::cli
