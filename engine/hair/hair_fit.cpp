#include "hair/hair_fit.h"

#include "hair/hair_mesh.h"
#include "segment/person_mask.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace facestyler {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr int kDirections = 36;  // over the upper half of the image plane, 5 degrees apart

glm::vec2 dirOf(float angle) { return {std::cos(angle), -std::sin(angle)}; }  // image y grows downwards

float wrapAngle(float a) {
  while (a > kPi) a -= 2.0f * kPi;
  while (a < -kPi) a += 2.0f * kPi;
  return a;
}

}  // namespace

float hairOutlineRadius(const std::array<glm::vec2, kHairPointCount>& projected, glm::vec2 centre, float angle) {
  // The outline between neighbouring points: the farthest projection within 12 degrees.
  float r = 0.0f;
  for (const glm::vec2& p : projected) {
    const glm::vec2 d = p - centre;
    const float a = std::atan2(-d.y, d.x);
    if (std::abs(wrapAngle(a - angle)) < glm::radians(12.0f))
      r = std::max(r, glm::length(d) * std::cos(wrapAngle(a - angle)));
  }
  return r;
}

float maskOutlineRadius(const Image8& mask, glm::vec2 centre, float angle, float start) {
  const glm::vec2 dir = dirOf(angle);
  float last = -1.0f;
  const float limit = float(std::max(mask.width, mask.height));
  for (float r = start; r < limit; r += 1.0f) {
    const glm::vec2 p = centre + dir * r;
    if (p.x < 0 || p.y < 0 || p.x >= float(mask.width) || p.y >= float(mask.height))
      return -1.0f;  // runs off the photo
    if (isPerson(mask.at(int(p.x), int(p.y)))) last = r;
    else if (last >= 0.0f && r - last > 3.0f)
      break;  // left the person (past small gaps)
  }
  return last;
}

int pullOutlinePointsInside(FeaturePointSet& points, const GenericHead& calibrated, const ViewProjection& view,
                            const Image8& mask) {
  if (mask.empty()) return 0;
  const glm::vec2 size(float(mask.width), float(mask.height));
  const glm::vec3 centre3(0.5f * (points.at({10, 1}).x + points.at({10, 2}).x),
                          0.5f * (points.at({10, 1}).y + points.at({10, 2}).y),
                          0.5f * (points.at({11, 1}).z + points.at({11, 6}).z));
  const glm::vec2 centre = view.textureCoordinate(centre3) * size;
  auto inside = [&](glm::vec2 q) {
    return q.x >= 0 && q.y >= 0 && q.x < size.x && q.y < size.y && isPerson(mask.at(int(q.x), int(q.y)));
  };
  int moved = 0;
  std::vector<FdpId> ids = {{11, 2}, {11, 3}, {11, 4}, {11, 5}, {11, 6}};
  for (uint8_t i = 1; i <= 10; ++i) ids.push_back({10, i});
  // The skull's outline above the ears against the person's.
  const float mm6 = glm::length(view.textureCoordinate(centre3 + 0.006f * view.up) * size - centre);
  std::vector<glm::vec2> skin;
  for (const Vertex& v : calibrated.skin.vertices) skin.push_back(view.textureCoordinate(v.position) * size - centre);
  float shrink = 1.0f;
  for (int k = 3; k <= kDirections - 3; ++k) {
    const float angle = kPi * float(k) / float(kDirections);
    float skull = 0.0f;
    for (const glm::vec2& d : skin)
      if (std::abs(wrapAngle(std::atan2(-d.y, d.x) - angle)) < glm::radians(3.0f))
        skull = std::max(skull, glm::length(d));
    if (skull <= 1.0f) continue;
    const float outline = maskOutlineRadius(mask, centre, angle, 0.5f * skull);
    if (outline > 0.0f) shrink = std::min(shrink, (outline - std::max(3.0f, mm6)) / skull);
  }
  shrink = std::clamp(shrink, 0.85f, 1.0f);
  if (shrink < 0.999f) {
    const glm::vec3 toCam = view.towardsCamera(centre3);
    for (FdpId id : ids) {
      if (!points[id]) continue;
      const glm::vec3 d = *points[id] - centre3, depth = glm::dot(d, toCam) * toCam;
      points[id] = centre3 + depth + (d - depth) * shrink;
      ++moved;
    }
  }
  for (FdpId id : ids) {
    if (!points[id] || id == FdpId{11, 5} || id == FdpId{11, 6}) continue;  // hair thickness; the back of the skull
    const glm::vec3 p = *points[id];
    const glm::vec2 q = view.textureCoordinate(p) * size;
    if (inside(q)) continue;
    const glm::vec2 toCentre = centre - q;
    const float length = glm::length(toCentre);
    if (length < 1.0f) continue;
    const glm::vec2 dir = toCentre / length;
    float t = 1.0f;
    while (t < length && !inside(q + dir * t)) t += 1.0f;
    if (t >= length) continue;  // the mask has no person between the point and the centre
    // Room for the hair between the skull and the outline: 6 mm, at least 3 pixels.
    const float room = std::max(3.0f, glm::length(view.textureCoordinate(p + 0.006f * view.up) * size - q));
    const glm::vec2 target = q + dir * std::min(t + room, length);
    glm::vec3 origin, ray;
    view.ray(target / size, origin, ray);
    points[id] = origin + ray * glm::dot(p - origin, ray);
    ++moved;
  }
  return moved;
}

HairFit fitHairToSilhouette(const std::array<glm::vec3, kHairPointCount>& points, const GenericHead& head,
                            const ViewProjection& view, const Image8& mask, bool scaleDepth) {
  HairFit fit;
  fit.points = points;
  if (mask.empty()) return fit;
  const glm::vec2 size(float(mask.width), float(mask.height));
  auto px = [&](const glm::vec3& p) { return view.textureCoordinate(p) * size; };
  auto P = [&](int g, int i) { return head.point({uint8_t(g), uint8_t(i)}); };
  const glm::vec3 centre3(0.5f * (P(10, 1).x + P(10, 2).x), 0.5f * (P(10, 1).y + P(10, 2).y),
                          0.5f * (P(11, 1).z + P(11, 6).z));
  const glm::vec2 centre = px(centre3);
  std::array<glm::vec2, kHairPointCount> projected{};
  for (size_t i = 0; i < kHairPointCount; ++i) projected[i] = px(points[i]);

  // Ratio of the mask's outline to the hair's, per direction over the upper half.
  std::array<float, kDirections + 1> ratio{};
  std::array<bool, kDirections + 1> known{};
  for (int k = 0; k <= kDirections; ++k) {
    const float angle = kPi * float(k) / float(kDirections);
    const float hair = hairOutlineRadius(projected, centre, angle);
    if (hair <= 1.0f) continue;
    const float outline = maskOutlineRadius(mask, centre, angle, 0.5f * hair);
    if (outline <= 0.0f) continue;
    ratio[size_t(k)] = std::clamp(outline / hair, 0.8f, 1.6f);
    known[size_t(k)] = true;
    ++fit.directions;
  }
  if (fit.directions < 6) return fit;  // the mask says too little: keep the points
  // Fill unknown directions from the nearest known ones, then smooth.
  for (int k = 0; k <= kDirections; ++k) {
    if (known[size_t(k)]) continue;
    for (int d = 1; d <= kDirections; ++d) {
      if (k - d >= 0 && known[size_t(k - d)]) {
        ratio[size_t(k)] = ratio[size_t(k - d)];
        break;
      }
      const auto after = size_t(k) + size_t(d);
      if (k + d <= kDirections && known[after]) {
        ratio[size_t(k)] = ratio[after];
        break;
      }
    }
  }
  std::array<float, kDirections + 1> smooth{};
  for (int k = 0; k <= kDirections; ++k) {
    float sum = 0.0f, w = 0.0f;
    for (int d = -1; d <= 1; ++d) {
      const int j = std::clamp(k + d, 0, kDirections);
      const float wt = 2.0f - float(std::abs(d));
      sum += wt * ratio[size_t(j)];
      w += wt;
    }
    smooth[size_t(k)] = sum / w;
  }
  float mean = 0.0f;
  for (float r : smooth) mean += r / float(kDirections + 1);
  fit.meanScale = mean;

  // Scale each point's offset: in the image plane by its direction's ratio
  // (below the centre's height: the ratio at the horizon), in depth by the
  // mean (a front view only).
  const glm::vec3 toCam = view.towardsCamera(centre3);
  for (size_t i = 0; i < kHairPointCount; ++i) {
    const glm::vec3 d = points[i] - centre3;
    const glm::vec3 depth = glm::dot(d, toCam) * toCam, plane = d - depth;
    const glm::vec2 q = projected[i] - centre;
    float angle = std::atan2(-q.y, q.x);
    if (angle < 0.0f) angle = q.x >= 0.0f ? 0.0f : kPi;
    const float f = angle / kPi * float(kDirections);
    const int k0 = std::clamp(int(f), 0, kDirections), k1 = std::min(k0 + 1, kDirections);
    // Points on the outline take the whole ratio; those facing the camera (the
    // hairline, the fringe) or facing away keep their place in the plane.
    // The base ring (slice 20) stays on the head, where hair grows from; the rings above take the volume.
    const float outline = (1.0f - std::abs(glm::dot(glm::normalize(d), toCam))) *
                          std::clamp(float(hairPoints()[i].group - 20) / 2.0f, 0.0f, 1.0f);
    const float s = 1.0f + (glm::mix(smooth[size_t(k0)], smooth[size_t(k1)], f - float(k0)) - 1.0f) * outline;
    const float depthScale =
        scaleDepth ? 1.0f + (mean - 1.0f) * std::clamp(float(hairPoints()[i].group - 20) / 2.0f, 0.0f, 1.0f) : 1.0f;
    glm::vec3 p = centre3 + plane * s + depth * depthScale;
    // Never inside the skin: out past the skull along the ray from the centre.
    const glm::vec3 ray = glm::normalize(p - centre3);
    fit.points[i] =
        centre3 + ray * std::max(glm::length(p - centre3), skinExtentAlong(head.skin, centre3, ray) + 0.004f);
  }
  return fit;
}

}  // namespace facestyler
