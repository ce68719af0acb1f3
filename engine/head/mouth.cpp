#include "head/mouth.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace facestyler {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// Atlas regions (u ranges); v = 0 is the top of the texture.
constexpr float kTeethU0 = 0.0f, kTeethU1 = 0.5f, kCavityU0 = 0.5f, kCavityU1 = 0.75f, kTongueU0 = 0.75f,
                kTongueU1 = 1.0f;

struct Builder {
  MouthInterior m;
  uint32_t add(glm::vec3 p, glm::vec3 n, glm::vec2 uv, MouthPart part, float jaw, float tip = 0.0f) {
    m.mesh.vertices.push_back({p, glm::normalize(n), uv});
    m.part.push_back(part);
    m.jaw.push_back(jaw);
    m.tongueTip.push_back(tip);
    return uint32_t(m.mesh.vertices.size() - 1);
  }
  void quad(uint32_t a, uint32_t b, uint32_t c, uint32_t d) {  // a b / d c, counter-clockwise seen from the normal side
    m.mesh.indices.insert(m.mesh.indices.end(), {a, d, b, b, d, c});
  }
  // A grid of (columns + 1) x (rows + 1) vertices from `at(s, t)`, s, t in [0, 1].
  template <typename At>
  void grid(int columns, int rows, At at) {
    const auto first = uint32_t(m.mesh.vertices.size());
    for (int r = 0; r <= rows; ++r)
      for (int c = 0; c <= columns; ++c) at(float(c) / float(columns), float(r) / float(rows));
    const auto w = uint32_t(columns + 1);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < columns; ++c) {
        const uint32_t a = first + uint32_t(r) * w + uint32_t(c);
        quad(a, a + 1, a + 1 + w, a + w);
      }
  }
};

}  // namespace

MouthInterior buildMouthInterior(const GenericHead& head) {
  auto P = [&](int g, int i) { return head.point({uint8_t(g), uint8_t(i)}); };
  Builder b;
  // The lip line and the teeth FDPs.
  const float halfMouth = 0.5f * std::abs(P(8, 3).x - P(8, 4).x);
  const float cx = 0.5f * (P(8, 3).x + P(8, 4).x);
  const float bite = 0.5f * (P(9, 10).y + P(9, 11).y);
  const float front = std::min(P(9, 10).z, P(9, 11).z) - 0.001f;  // teeth just behind the lips
  const float upperTop = P(9, 8).y + 0.004f, lowerBottom = P(9, 9).y - 0.004f;  // gums run up under the lips
  // The dental arch: a parabola from the front teeth back past the mouth corners.
  const float archHalf = 1.1f * halfMouth, archDepth = 1.3f * halfMouth;
  auto arch = [&](float s) {  // s in [-1, 1], left (+x) to right
    return glm::vec3(cx + archHalf * s, 0.0f, front - archDepth * s * s);
  };
  auto archNormal = [&](float s) { return glm::vec3(2.0f * archDepth * s / archHalf * 0.5f, 0.0f, 1.0f); };
  // Upper teeth: from the gum down to the bite line; lower: from the bite line down.
  for (int row = 0; row < 2; ++row) {
    const bool upper = row == 0;
    const float y0 = upper ? upperTop : bite - 0.001f, y1 = upper ? bite : lowerBottom;
    b.grid(24, 2, [&](float s, float t) {
      const float a = 2.0f * s - 1.0f;
      glm::vec3 p = arch(a);
      p.y = y0 + (y1 - y0) * t;
      p.z -= 0.0015f * (upper ? t : 1.0f - t);  // teeth lean in a little at the edge
      const glm::vec2 uv(kTeethU0 + (kTeethU1 - kTeethU0) * s, (upper ? 0.0f : 0.5f) + 0.5f * t);
      b.add(p, archNormal(a), uv, upper ? MouthPart::UpperTeeth : MouthPart::LowerTeeth, upper ? 0.0f : 1.0f);
    });
  }
  // The cavity: the back half of an ellipsoid behind the teeth, open towards the lips,
  // its inside facing forward. Its floor follows the jaw.
  const float rx = 0.95f * halfMouth, ry = std::max(0.8f * halfMouth, 0.5f * (upperTop - lowerBottom) + 0.006f),
              rz = 1.6f * halfMouth;
  const glm::vec3 cc(cx, bite, front + 0.002f);
  b.grid(24, 12, [&](float s, float t) {
    const float phi = kPi * (s - 0.5f);       // around, left to right
    const float theta = kPi * (t - 0.5f);     // top to bottom
    const glm::vec3 dir(std::sin(phi) * std::cos(theta), -std::sin(theta), -std::cos(phi) * std::cos(theta));
    const glm::vec3 p = cc + glm::vec3(rx, ry, rz) * dir;
    const float jaw = std::clamp((bite - p.y) / (0.5f * ry), 0.0f, 1.0f);
    b.add(p, -dir, {kCavityU0 + (kCavityU1 - kCavityU0) * s, t}, MouthPart::Cavity, jaw);
  });
  // The tongue: the upper half of a flattened ellipsoid on the mouth's floor,
  // its tip (6.1) behind the lower teeth.
  const glm::vec3 tip = P(6, 1), body = P(6, 2);
  const float tx = std::max(std::abs(P(6, 3).x - P(6, 4).x) * 0.5f, 0.6f * halfMouth);
  const float tz = std::max(0.5f * (tip.z - body.z) + 0.5f * (front - 0.004f - body.z), 0.01f);
  const glm::vec3 tc(cx, P(9, 11).y - 0.006f, front - 0.004f - tz);
  b.grid(16, 8, [&](float s, float t) {
    const float phi = 2.0f * kPi * s, theta = 0.5f * kPi * t;  // t = 0 the crown, 1 the rim
    const glm::vec3 dir(std::cos(phi) * std::sin(theta), std::cos(theta), std::sin(phi) * std::sin(theta));
    const glm::vec3 p = tc + glm::vec3(tx, 0.0045f, tz) * dir;
    const float along = std::clamp((p.z - (tc.z - tz)) / (2.0f * tz), 0.0f, 1.0f);  // 0 root, 1 tip
    b.add(p, dir, {kTongueU0 + (kTongueU1 - kTongueU0) * s, t}, MouthPart::Tongue, 1.0f, along * along);
  });
  return b.m;
}

Image8 mouthTexture(int size) {
  Image8 img(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float u = (float(x) + 0.5f) / float(size), v = (float(y) + 0.5f) / float(size);
      glm::vec3 c;
      if (u < kTeethU1) {
        // 14 teeth per arch: ivory, a shaded gap between neighbours, pink gums away from the bite line.
        const float s = (u - kTeethU0) / (kTeethU1 - kTeethU0);
        const float tooth = std::abs(std::fmod(s * 14.0f, 1.0f) - 0.5f) * 2.0f;  // 0 mid-tooth, 1 at a gap
        const float fromBite = v < 0.5f ? 1.0f - v / 0.5f : (v - 0.5f) / 0.5f;   // 0 at the bite line
        const glm::vec3 ivory(0.93f, 0.90f, 0.82f), gum(0.78f, 0.42f, 0.42f);
        c = ivory * (1.0f - 0.22f * std::pow(tooth, 8.0f)) * (1.0f - 0.12f * fromBite);
        const float gumLine = 0.62f + 0.08f * (1.0f - tooth * tooth);
        if (fromBite > gumLine) c = gum;
      } else if (u < kCavityU1) {
        const float depth = std::sin(kPi * (u - kCavityU0) / (kCavityU1 - kCavityU0)) * std::sin(kPi * v);
        c = glm::mix(glm::vec3(0.45f, 0.12f, 0.12f), glm::vec3(0.18f, 0.03f, 0.04f), depth);
      } else {
        const float grain = 0.04f * std::sin(float(x) * 1.7f) * std::sin(float(y) * 2.3f);
        c = glm::vec3(0.74f, 0.36f, 0.37f) + grain;
      }
      uint8_t* p = img.at(x, y);
      for (int k = 0; k < 3; ++k) p[k] = uint8_t(std::lround(255.0f * std::clamp(c[k], 0.0f, 1.0f)));
      p[3] = 255;
    }
  return img;
}

}  // namespace facestyler
