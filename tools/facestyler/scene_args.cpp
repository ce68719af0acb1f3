#include "scene_args.h"

#include "core/error.h"
#include "lighting/sh.h"
#include "pipeline/playable_head.h"

namespace facestyler::cli {

void addSceneOptions(CLI::App* sub, SceneArgs& a) {
  sub->add_option("--environment", a.environment,
                  "Background image, or 'photo': the head's own photograph with the person taken out");
  sub->add_option("--light", a.light, "Light on the head: photo (the photograph's own), studio or flat")
      ->check(checkLightName)
      ->capture_default_str();
  sub->add_flag("--head-only", a.headOnly, "The head alone, without the neck and shoulders");
  sub->add_option("--blur", a.blur, "Background blur radius (pixels)")->check(CLI::Range(0.0f, 200.0f));
  sub->add_option("--zoom", a.zoom, "Camera zoom (1 = the head fills the height)")->check(CLI::Range(0.05f, 20.0f));
  sub->add_option("--yaw", a.yaw, "Camera yaw in degrees (positive: from the person's left)")
      ->check(CLI::Range(-180.0f, 180.0f));
  sub->add_option("--pitch", a.pitch, "Camera pitch in degrees (positive: from above)")
      ->check(CLI::Range(-68.0f, 68.0f));
}

std::string checkLightName(const std::string& name) {
  try {
    lightModeFromName(name);
    return {};
  } catch (const Error& e) {
    return e.what();
  }
}

void applySceneArgs(TalkingHead& scene, const SceneArgs& a, const std::filesystem::path& headDir) {
  scene.head().setLightMode(lightModeFromName(a.light));
  scene.options().bust = !a.headOnly;
  scene.camera().zoom = a.zoom;
  if (a.yaw != glm::degrees(OrbitCamera{}.yaw)) scene.camera().yaw = glm::radians(a.yaw);
  if (a.pitch != glm::degrees(OrbitCamera{}.pitch)) scene.camera().pitch = glm::radians(a.pitch);
  if (!a.environment.empty()) {
    scene.environment().load(environmentFile(a.environment, headDir).string());
    scene.environment().setBlurRadius(a.blur);
  }
}

}  // namespace facestyler::cli
