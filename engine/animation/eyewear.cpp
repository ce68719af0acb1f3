#include "animation/eyewear.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace facestyler {
namespace {

constexpr float kTau = 2.0f * std::numbers::pi_v<float>;

float luminanceAt(const Image8& map, glm::vec2 uv) {
  const int x = std::clamp(int((uv.x - std::floor(uv.x)) * float(map.width)), 0, map.width - 1);
  const int y = std::clamp(int(uv.y * float(map.height)), 0, map.height - 1);
  const uint8_t* p = map.at(x, y);
  return 0.299f * float(p[0]) + 0.587f * float(p[1]) + 0.114f * float(p[2]);
}

EyeRim findRim(const Image8& map, const TriangleMesh& skin, const GenericHead& head, FdpId pupil, FdpId outer,
               FdpId inner) {
  EyeRim rim;
  auto uvOf = [&](FdpId id) {
    const int32_t v = head.fdpVertex[fdpIndex(id)];
    return v >= 0 && size_t(v) < skin.vertices.size() ? skin.vertices[size_t(v)].uv : glm::vec2(-1.0f);
  };
  const glm::vec2 a = uvOf(outer), b = uvOf(inner);
  if (a.x < 0.0f || b.x < 0.0f) return rim;
  rim.centre = 0.5f * (a + b);  // the eye's middle (the pupil is off the skin)
  (void)pupil;
  const float half = 0.5f * glm::length(a - b);
  if (half <= 0.0f) return rim;
  // Along each ray from just beyond the eye's corners out to 2.4 eye widths:
  // the darkest dip against the ray's own brightness.
  const int steps = 48;
  const float r0 = 1.1f * half, r1 = 2.6f * half;
  std::vector<float> at(kRimRays, -1.0f);
  int hits = 0;
  for (int k = 0; k < kRimRays; ++k) {
    const float angle = kTau * float(k) / float(kRimRays);
    const glm::vec2 d(std::cos(angle), -std::sin(angle));  // v grows downwards
    std::vector<float> lum(steps);
    for (int s = 0; s < steps; ++s)
      lum[size_t(s)] = luminanceAt(map, rim.centre + d * (r0 + (r1 - r0) * float(s) / float(steps - 1)));
    std::vector<float> sorted = lum;
    std::nth_element(sorted.begin(), sorted.begin() + steps * 3 / 4, sorted.end());
    const float bright = sorted[size_t(steps * 3 / 4)];
    const auto dark = std::min_element(lum.begin(), lum.end());
    if (bright > 40.0f && *dark < 0.55f * bright) {
      // The rim's inner edge: going in from the darkest point, where it is no longer dark.
      int s = int(dark - lum.begin());
      while (s > 0 && lum[size_t(s - 1)] < 0.75f * bright) --s;
      at[size_t(k)] = r0 + (r1 - r0) * float(s) / float(steps - 1);
      ++hits;
    }
  }
  // Frames are darkest above the eye (a light lower rim may not show at all):
  // most rays over the upper half must meet one, and a third of all.
  int upper = 0, upperHits = 0;
  for (int k = 0; k < kRimRays; ++k) {
    const float angle = 360.0f * float(k) / float(kRimRays);
    if (angle < 20.0f || angle > 160.0f) continue;
    ++upper;
    upperHits += at[size_t(k)] > 0.0f;
  }
  // And beside the eye, out from both corners (where brows do not reach but a
  // frame's sides do): two of the five rays each side.
  auto sideHits = [&](int middle) {
    int n = 0;
    for (int j = -2; j <= 2; ++j) n += at[size_t((middle + j + kRimRays) % kRimRays)] > 0.0f;
    return n;
  };
  if (hits < kRimRays / 3 || upperHits * 10 < upper * 6 || sideHits(0) < 2 || sideHits(kRimRays / 2) < 2) return rim;
  // Smoothed round the eye over the rays that met it; where none did, no rim
  // holds the lid (the edge at the rays' end).
  rim.inner.assign(kRimRays, r1);
  for (int k = 0; k < kRimRays; ++k) {
    if (at[size_t(k)] <= 0.0f) continue;
    float sum = 0.0f, n = 0.0f;
    for (int j = -1; j <= 1; ++j) {
      const float v = at[size_t((k + j + kRimRays) % kRimRays)];
      if (v > 0.0f) sum += v, n += 1.0f;
    }
    rim.inner[size_t(k)] = sum / n;
  }
  // A rim is a ring: where neighbouring rays both meet it, its distance changes smoothly.
  int jumps = 0, pairs = 0;
  for (int k = 0; k < kRimRays; ++k) {
    const float here = at[size_t(k)], next = at[size_t((k + 1) % kRimRays)];
    if (here <= 0.0f || next <= 0.0f) continue;
    ++pairs;
    jumps += std::abs(here - next) > 0.35f * half;
  }
  rim.found = pairs > 0 && jumps * 5 <= pairs * 2;
  return rim;
}

}  // namespace

Eyewear detectEyewear(const Image8& faceMap, const TriangleMesh& skin, const GenericHead& head) {
  Eyewear e;
  if (faceMap.empty()) return e;
  e.eyes[0] = findRim(faceMap, skin, head, {3, 5}, {3, 7}, {3, 11});
  e.eyes[1] = findRim(faceMap, skin, head, {3, 6}, {3, 12}, {3, 8});
  return e;
}

size_t holdEyewearStill(AnimationRig& rig, const Eyewear& eyewear, const TriangleMesh& skin) {
  if (!eyewear.found()) return 0;
  size_t held = 0;
  for (size_t v = 0; v < rig.influences.size() && v < skin.vertices.size(); ++v) {
    auto& inf = rig.influences[v];
    bool lid = false;
    for (int k = 0; k < 8; ++k) lid = lid || (inf.fap[k / 4][k % 4] >= 19 && inf.fap[k / 4][k % 4] <= 22);
    if (!lid) continue;
    // Which eye: the nearer rim centre.
    const glm::vec2 uv = skin.vertices[v].uv;
    const EyeRim& rim = glm::length(uv - eyewear.eyes[0].centre) < glm::length(uv - eyewear.eyes[1].centre)
                            ? eyewear.eyes[0]
                            : eyewear.eyes[1];
    const glm::vec2 d = uv - rim.centre;
    float angle = std::atan2(-d.y, d.x);
    if (angle < 0.0f) angle += kTau;
    const float f = angle / kTau * float(kRimRays);
    const int k0 = int(f) % kRimRays, k1 = (k0 + 1) % kRimRays;
    const float t = f - std::floor(f);
    const float edge = rim.inner[size_t(k0)] * (1.0f - t) + rim.inner[size_t(k1)] * t;
    const float keep = std::clamp((edge - glm::length(d)) / (0.1f * edge), 0.0f, 1.0f);
    if (keep >= 1.0f) continue;
    for (int k = 0; k < 8; ++k) {
      const uint32_t fap = inf.fap[k / 4][k % 4];
      if (fap >= 19 && fap <= 22) inf.weight[k / 4][k % 4] *= keep;
    }
    ++held;
  }
  return held;
}

}  // namespace facestyler
