#include "calibration/calibrate.h"

#include "calibration/rbf.h"
#include "core/error.h"
#include "mesh/mesh_ops.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace facestyler {

FeaturePointSet featurePointsOf(const GenericHead& head) {
  FeaturePointSet set;
  for (size_t i = 0; i < kFaceFdpCount; ++i) set.face[i] = head.fdp[i];
  return set;
}

float headSize(const GenericHead& head) { return glm::length(boundsOf(head.skin).size()); }

namespace {

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

void requireOrder(const FeaturePointSet& s, FdpId a, FdpId b, int axis, const char* what) {
  if (s.at(a)[axis] <= s.at(b)[axis])
    throw FeaturePointError("feature points are inconsistent: " + toString(a) + " must be " + what + " " + toString(b),
                            {a, b});
}

void checkPlausible(const FeaturePointSet& s) {
  requireOrder(s, {3, 5}, {3, 6}, 0, "left of (+x from)");
  requireOrder(s, {8, 3}, {8, 4}, 0, "left of (+x from)");
  requireOrder(s, {10, 1}, {10, 2}, 0, "left of (+x from)");
  requireOrder(s, {11, 4}, {3, 5}, 1, "above");
  requireOrder(s, {3, 5}, {9, 3}, 1, "above");
  requireOrder(s, {9, 3}, {8, 1}, 1, "above");
  requireOrder(s, {8, 1}, {8, 2}, 1, "above");
  requireOrder(s, {8, 2}, {2, 1}, 1, "above");
  requireOrder(s, {9, 3}, {10, 1}, 2, "in front of (+z from)");
  requireOrder(s, {9, 3}, {11, 6}, 2, "in front of (+z from)");
}

}  // namespace

CalibratedHead calibrate(const GenericHead& generic, const FeaturePointSet& placed) {
  const float size = headSize(generic);
  std::vector<glm::vec3> controls, targets;
  std::vector<FdpId> ids;
  std::string missing;
  std::vector<FdpId> missingIds;
  for (size_t i = 0; i < kFaceFdpCount; ++i) {
    const FdpInfo& info = faceFdps()[i];
    if (info.source != FdpSource::Placed) continue;
    const auto& p = placed.face[i];
    if (!p) {
      missing += (missing.empty() ? "" : ", ") + toString(info.id);
      missingIds.push_back(info.id);
      continue;
    }
    if (!finite(*p))
      throw FeaturePointError("feature point " + toString(info.id) + " is not a finite number", {info.id});
    controls.push_back(generic.fdp[i]);
    targets.push_back(*p);
    ids.push_back(info.id);
  }
  if (!missing.empty()) throw FeaturePointError("feature points missing: " + missing, missingIds);
  // Distinct targets (two FDPs on one spot cannot be met by a smooth deformation).
  for (size_t i = 0; i < targets.size(); ++i)
    for (size_t j = i + 1; j < targets.size(); ++j)
      if (glm::length(targets[i] - targets[j]) < 1e-5f * size)
        throw FeaturePointError(
            "feature points " + toString(ids[i]) + " and " + toString(ids[j]) + " are at the same position",
            {ids[j], ids[i]});
  checkPlausible(placed);

  const RbfDeformation f(controls, targets);
  if (glm::determinant(f.linear()) <= 0.0f)
    throw FeaturePointError("feature points are inconsistent: they describe a mirrored or collapsed head", {});

  CalibratedHead out{generic, placed};
  for (Vertex& v : out.head.skin.vertices) v.position = f(v.position);
  for (size_t i = 0; i < kFaceFdpCount; ++i) {
    if (out.points.face[i] && faceFdps()[i].source == FdpSource::Placed) {
      out.head.fdp[i] = *out.points.face[i];
    } else {
      out.head.fdp[i] = f(generic.fdp[i]);  // teeth and tongue follow the deformation
      out.points.face[i] = out.head.fdp[i];
    }
  }
  // FDP vertices sit exactly on their points (the RBF interpolates; this removes rounding).
  for (size_t i = 0; i < kFaceFdpCount; ++i)
    if (generic.fdpVertex[i] >= 0) out.head.skin.vertices[size_t(generic.fdpVertex[i])].position = out.head.fdp[i];

  const size_t flipped = countFlippedTriangles(generic.skin, out.head.skin);
  if (flipped * 200 > generic.skin.triangleCount())
    throw FeaturePointError(
        "feature points are inconsistent: calibration folds " + std::to_string(flipped) + " triangles of the head", {});
  computeNormals(out.head.skin);

  // The bust: the deformation in full at the neck, fading within 8 cm below
  // it to the neck ring's mean motion and the head's width (the RBF's reach
  // grows with distance; the shoulders keep their shape).
  if (!out.head.bust.vertices.empty()) {
    float ringY = 1e30f;
    for (const Vertex& v : generic.skin.vertices) ringY = std::min(ringY, v.position.y);
    glm::vec3 ringMotion(0.0f), ringCentre(0.0f);
    size_t ring = 0;
    for (const Vertex& v : generic.skin.vertices)
      if (v.position.y < ringY + 0.002f) {
        ringMotion += f(v.position) - v.position;
        ringCentre += v.position;
        ++ring;
      }
    ringMotion /= float(std::max<size_t>(ring, 1));
    ringCentre /= float(std::max<size_t>(ring, 1));
    const float widen = std::clamp(f.linear()[0][0], 0.85f, 1.2f);
    for (Vertex& v : out.head.bust.vertices) {
      const float t = std::clamp((ringY - v.position.y) / 0.08f, 0.0f, 1.0f);
      const float s = t * t * (3.0f - 2.0f * t);
      glm::vec3 rigid = v.position + ringMotion;
      rigid.x = ringCentre.x + ringMotion.x + (v.position.x - ringCentre.x) * widen;
      v.position = glm::mix(f(v.position), rigid, s);
    }
    computeNormals(out.head.bust);
  }

  // Eyes: rigid (translation + uniform scale) so each pupil lands on 3.5 / 3.6.
  auto placeEye = [&](TriangleMesh& eye, glm::vec3& center, FdpId pupil, FdpId outer, FdpId inner) {
    const float genericWidth = glm::length(generic.point(outer) - generic.point(inner));
    const float width = glm::length(out.head.point(outer) - out.head.point(inner));
    const float s = std::clamp(genericWidth > 0.0f ? width / genericWidth : 1.0f, 0.75f, 1.33f);
    const glm::vec3 c = center;
    const glm::vec3 newCenter = out.head.point(pupil) - s * (generic.point(pupil) - c);
    for (Vertex& v : eye.vertices) v.position = newCenter + s * (v.position - c);
    center = newCenter;
  };
  placeEye(out.head.leftEye, out.head.leftEyeCenter, {3, 5}, {3, 7}, {3, 11});
  placeEye(out.head.rightEye, out.head.rightEyeCenter, {3, 6}, {3, 12}, {3, 8});
  return out;
}

}  // namespace facestyler
