#include "view_edit.h"

#include "point_groups.h"

#include <algorithm>
#include <cmath>

namespace facestyler::editor {

glm::vec3 ViewCamera::moveTo(const glm::vec3& p, glm::vec2 pixel) const {
  glm::vec3 origin, direction;
  projection.ray(pixel / size, origin, direction);
  const float along = glm::dot(direction, projection.forward);
  if (std::abs(along) < 1e-6f) return p;  // a ray in the plane: no single point
  const float t = glm::dot(p - origin, projection.forward) / along;
  return origin + direction * t;
}

ViewCamera makeViewCamera(const View& view, int imageWidth, int imageHeight) {
  return {makeViewProjection(view, imageWidth, imageHeight), glm::vec2(float(imageWidth), float(imageHeight))};
}

glm::vec2 ImageTransform::apply(glm::vec2 pixel) const {
  // Pixels have y down: anticlockwise as seen is a negative angle in (x, y).
  const glm::vec2 d = (pixel - pivot) * scale;
  const float c = std::cos(rotate), s = std::sin(rotate);
  return pivot + glm::vec2(c * d.x + s * d.y, -s * d.x + c * d.y) + translate;
}

void transformPoints(FeaturePointSet& points, std::span<const FdpId> ids, const ViewCamera& camera,
                     const ImageTransform& t, bool mirror) {
  for (FdpId id : ids) {
    std::optional<glm::vec3>& p = points[id];
    if (!p) continue;
    p = camera.moveTo(*p, t.apply(camera.pixelOf(*p)));
    if (!mirror) continue;
    const FdpId partner = mirrorPoint(id);
    if (partner == id || std::find(ids.begin(), ids.end(), partner) != ids.end()) continue;
    std::optional<glm::vec3>& q = points[partner];
    if (q) q = glm::vec3(-p->x, p->y, p->z);
  }
}

std::optional<glm::vec2> selectionCentre(const FeaturePointSet& points, std::span<const FdpId> ids,
                                         const ViewCamera& camera) {
  glm::vec2 sum(0.0f);
  int n = 0;
  for (FdpId id : ids)
    if (const auto& p = points[id]) {
      sum += camera.pixelOf(*p);
      ++n;
    }
  if (n == 0) return std::nullopt;
  return sum / float(n);
}

std::optional<FdpId> pick(const FeaturePointSet& points, std::span<const FdpId> candidates, const ViewCamera& camera,
                          glm::vec2 pixel, float radius) {
  std::optional<FdpId> best;
  float bestDistance = radius;
  for (FdpId id : candidates)
    if (const auto& p = points[id]) {
      const float d = glm::length(camera.pixelOf(*p) - pixel);
      if (d <= bestDistance) {
        bestDistance = d;
        best = id;
      }
    }
  return best;
}

std::vector<FdpId> pickBox(const FeaturePointSet& points, std::span<const FdpId> candidates, const ViewCamera& camera,
                           glm::vec2 a, glm::vec2 b) {
  const glm::vec2 lo = glm::min(a, b), hi = glm::max(a, b);
  std::vector<FdpId> inside;
  for (FdpId id : candidates)
    if (const auto& p = points[id]) {
      const glm::vec2 q = camera.pixelOf(*p);
      if (q.x >= lo.x && q.x <= hi.x && q.y >= lo.y && q.y <= hi.y) inside.push_back(id);
    }
  return inside;
}

}  // namespace facestyler::editor
