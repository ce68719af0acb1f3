#include "lighting/sh.h"

#include "core/error.h"
#include "sh_light.h"

#include <numbers>

namespace facestyler {

glm::vec3 shIrradiance(const ShLight& light, const glm::vec3& n) {
  glm::vec3 e(0.0f);
  for (int k = 0; k < FS_SH_COEFFICIENTS; ++k) e += light.c[size_t(k)] * shader_abi::shBasis(k, n);
  return e;
}

ShLight directionalLight(const glm::vec3& direction, float intensity, float ambient) {
  // The clamped cosine's SH convolution (Ramamoorthi and Hanrahan 2001): band l
  // of a delta light scaled by A_l = pi, 2 pi / 3, pi / 4.
  constexpr float pi = std::numbers::pi_v<float>;
  constexpr float band[9] = {pi, 2 * pi / 3, 2 * pi / 3, 2 * pi / 3, pi / 4, pi / 4, pi / 4, pi / 4, pi / 4};
  const glm::vec3 d = glm::normalize(direction);
  ShLight l;
  for (int k = 0; k < 9; ++k) l.c[size_t(k)] = glm::vec3(intensity * band[k] * shader_abi::shBasis(k, d));
  l.c[0] += glm::vec3(ambient / shader_abi::shBasis(0, d));
  return l;
}

LightMode lightModeFromName(std::string_view name) {
  if (name == "photo") return LightMode::Photo;
  if (name == "studio") return LightMode::Studio;
  if (name == "flat") return LightMode::Flat;
  throw Error(ErrorKind::InvalidInput, "unknown light '" + std::string(name.substr(0, 80)) + "' (the lights are " +
                                           std::string(kLightModeNames) + ")");
}

std::string_view lightModeName(LightMode mode) {
  switch (mode) {
    case LightMode::Photo: return "photo";
    case LightMode::Studio: return "studio";
    case LightMode::Flat: return "flat";
  }
  return "flat";
}

ShLight studioLight() {
  ShLight key = directionalLight({0.35f, 0.5f, 1.0f}, 0.62f, 0.36f);
  const ShLight fill = directionalLight({-0.8f, 0.1f, 0.6f}, 0.2f, 0.0f);
  for (size_t k = 0; k < 9; ++k) key.c[k] += fill.c[k];
  return key;
}

ShLight sceneLight(LightMode mode, const ShLight& photo) {
  switch (mode) {
    case LightMode::Photo: return photo;
    case LightMode::Studio: return studioLight();
    case LightMode::Flat: return ShLight::flat();
  }
  return ShLight::flat();
}

}  // namespace facestyler
