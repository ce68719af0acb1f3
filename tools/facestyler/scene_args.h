// The headless scene's options that `play` and `say` share: the environment,
// its blur, and the camera (zoom, yaw, pitch).
#pragma once

#include "render/talking_head.h"

#include <CLI/CLI.hpp>
#include <glm/trigonometric.hpp>

#include <filesystem>
#include <string>

namespace facestyler::cli {

struct SceneArgs {
  std::string environment;      // a file, or "photo": the head's photograph without the person
  std::string light = "photo";  // photo | studio | flat
  bool headOnly = false;        // no bust
  float blur = 8.0f;
  float zoom = 1.0f;
  // Degrees: the camera turned towards the person's left, and from above (default: the player's camera).
  float yaw = glm::degrees(OrbitCamera{}.yaw), pitch = glm::degrees(OrbitCamera{}.pitch);
};

void addSceneOptions(CLI::App* sub, SceneArgs& a);
// Loads the environment (an Error naming the file if it cannot be read), sets
// the camera, the light and the bust.
void applySceneArgs(TalkingHead& scene, const SceneArgs& a, const std::filesystem::path& headDir);

// CLI11 check of a --light name: the engine's message, listing the names.
std::string checkLightName(const std::string& name);

}  // namespace facestyler::cli
