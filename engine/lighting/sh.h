// Spherical-harmonic light on the CPU (the shaders' twin: sh_light.h), and the
// scene lights a renderer may put on the albedo: the photograph's own light
// (the front view's, fitted by light_fit.h, attached to the world), a studio
// light (a key, a fill and ambient) or none (flat: the albedo as it is).
#pragma once

#include "project/lighting_file.h"

#include <glm/glm.hpp>

#include <string>
#include <string_view>

namespace facestyler {

// E(n) for a unit normal in model space.
glm::vec3 shIrradiance(const ShLight& light, const glm::vec3& unitNormal);

// The light of one directional source of `intensity` towards unit `direction`
// (irradiance max(0, n . direction) x intensity, in 9 coefficients) plus
// `ambient` from everywhere.
ShLight directionalLight(const glm::vec3& direction, float intensity, float ambient);

enum class LightMode { Photo, Studio, Flat };
inline constexpr std::string_view kLightModeNames = "photo, studio, flat";

// Error(InvalidInput) naming the known names for any other.
LightMode lightModeFromName(std::string_view name);
std::string_view lightModeName(LightMode mode);

// A key from the upper front left, a fill from the right and ambient.
ShLight studioLight();

// What a renderer multiplies the albedo by: the photograph's light, the studio's, or 1.
ShLight sceneLight(LightMode mode, const ShLight& photo);

}  // namespace facestyler
