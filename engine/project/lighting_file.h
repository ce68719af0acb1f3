// The light of each photograph as second-order spherical harmonics, and the
// bake's lighting file (lighting.txt) that carries it:
//
//   # comments
//   facestyler-lighting 1
//   view front delit samples 8123 residual 0.021
//   r c0 c1 c2 c3 c4 c5 c6 c7 c8
//   g c0 ... c8
//   b c0 ... c8
//   view left not-delit samples 0 residual 0
//   ...
//
// Per channel E(n) = sum_k c_k Y_k(n), Y the real SH basis in the order of
// shaders/include/sh_light.h, n a unit normal in the head's model space (metres,
// y up, the face towards +z). The albedo map times E(normal) is the
// photograph's shading; E averages 1 over the skin the fit used. The first
// view is the light renderers use for `--light photo` (the front view's).
// "not-delit": the photograph had no skin the fit could use; its light is
// flat (E = 1) and its colours went into the map as they were.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace facestyler {

// Evaluated by shIrradiance (GLSL) and lighting/sh.h (C++).
struct ShLight {
  std::array<glm::vec3, 9> c{};  // RGB coefficient per basis function

  static ShLight flat();  // E = 1 everywhere
  bool finite() const;
};

struct ViewLighting {
  std::string view;  // the project view's name
  ShLight light = ShLight::flat();
  bool delit = false;     // the fit found skin enough; else the light is flat
  size_t samples = 0;     // skin samples the fit kept
  float residual = 0.0f;  // their robust RMS residual, relative to the mean skin level
};

struct LightingFile {
  std::vector<ViewLighting> views;  // views[0]: the light the renderers use
};

std::string formatLighting(const LightingFile& lighting);
void writeLighting(const std::filesystem::path& path, const LightingFile& lighting);
LightingFile parseLighting(std::string_view text, const std::string& fileName);
LightingFile readLighting(const std::filesystem::path& path);

}  // namespace facestyler
