#include "hair/hair_mesh.h"

#include "core/error.h"
#include "mesh/mesh_ops.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace facestyler {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// Longitude of a strip: strip 1 at the back, increasing towards the person's left.
float stripAngle(int strip) { return 2.0f * kPi * float(strip - 1) / 20.0f; }

glm::vec3 stripDirection(int strip) {
  const float a = stripAngle(strip);
  return {std::sin(a), 0.0f, -std::cos(a)};  // a = 0: -z (back); a = pi/2: +x (left)
}

}  // namespace

float skinExtentAlong(const TriangleMesh& skin, const glm::vec3& centre, const glm::vec3& ray) {
  float extent = 0.0f;
  for (const Vertex& v : skin.vertices) {
    const glm::vec3 d = v.position - centre;
    const float along = glm::dot(d, ray);
    if (along > 0.0f && glm::length(d - along * ray) < 0.012f) extent = std::max(extent, along);
  }
  return extent;
}

glm::vec3 skullCentre(const GenericHead& head) {
  auto P = [&](int g, int i) { return head.point({uint8_t(g), uint8_t(i)}); };
  return {0.5f * (P(10, 1).x + P(10, 2).x), 0.5f * (P(10, 1).y + P(10, 2).y), 0.5f * (P(11, 1).z + P(11, 6).z)};
}

std::array<glm::vec3, kHairPointCount> fitHairHemisphere(const GenericHead& head) {
  auto P = [&](int g, int i) { return head.point({uint8_t(g), uint8_t(i)}); };
  const glm::vec3 top = P(11, 5);
  const glm::vec3 center = skullCentre(head);
  const float ax = 0.5f * std::abs(P(10, 1).x - P(10, 2).x);
  const float az = 0.5f * std::abs(P(11, 1).z - P(11, 6).z);
  const float ay = top.y - center.y;
  if (ax <= 0.0f || az <= 0.0f || ay <= 0.0f)
    throw Error(ErrorKind::InvalidInput, "hair: skull feature points (10.1, 10.2, 11.1, 11.5, 11.6) are degenerate");
  const float yFront = P(11, 1).y, ySide = 0.5f * (P(10, 1).y + P(10, 2).y) + 0.004f;
  const float yBack = 0.5f * (0.5f * (P(10, 5).y + P(10, 6).y) + ySide);

  std::array<glm::vec3, kHairPointCount> points{};
  size_t n = 0;
  for (int slice = 20; slice <= 26; ++slice) {
    const float t = float(slice - 20) / 6.0f;
    for (uint8_t strip : hairStrips(slice)) {
      const glm::vec3 dir = stripDirection(strip);
      const float front = dir.z;  // +1 at the face, -1 at the back
      const float yBase = ySide + (yFront - ySide) * std::max(front, 0.0f) + (yBack - ySide) * std::max(-front, 0.0f);
      const float phiBase = std::asin(std::clamp((yBase - center.y) / ay, -0.9f, 0.95f));
      const float phi = phiBase + t * (0.5f * kPi - phiBase);
      glm::vec3 p = center + glm::vec3(ax * std::cos(phi) * dir.x, ay * std::sin(phi), az * std::cos(phi) * dir.z);
      // Never inside the skin: push out past the skull along the ray from the centre.
      const glm::vec3 ray = glm::normalize(p - center);
      const float r = std::max(glm::length(p - center), skinExtentAlong(head.skin, center, ray) + 0.006f);
      points[n++] = center + ray * r;
    }
  }
  return points;
}

HairMesh buildHairMesh(const std::array<glm::vec3, kHairPointCount>& points) {
  HairMesh hair;
  hair.points = points;
  auto index = [](int slice, int strip) { return uint32_t(*hairPointIndex({uint8_t(slice), uint8_t(strip)})); };
  for (int slice = 20; slice < 26; ++slice) {
    const auto lower = hairStrips(slice);
    const auto upper = hairStrips(slice + 1);
    if (upper.size() == 1) {  // fan to the pole
      for (size_t i = 0; i < lower.size(); ++i) {
        const uint32_t a = index(slice, lower[i]), b = index(slice, lower[(i + 1) % lower.size()]);
        hair.indices.insert(hair.indices.end(), {a, b, index(slice + 1, upper[0])});
      }
      continue;
    }
    // Zipper: walk both rings by strip angle, always advancing the ring whose
    // next point comes first; each step makes one triangle.
    size_t i = 0, j = 0;
    const size_t nl = lower.size(), nu = upper.size();
    while (i < nl || j < nu) {
      const uint32_t l0 = index(slice, lower[i % nl]), u0 = index(slice + 1, upper[j % nu]);
      const float nextLower = i < nl ? stripAngle(i + 1 < nl ? lower[i + 1] : lower[0] + 20) : 1e9f;
      const float nextUpper = j < nu ? stripAngle(j + 1 < nu ? upper[j + 1] : upper[0] + 20) : 1e9f;
      if (nextLower <= nextUpper) {
        const uint32_t l1 = index(slice, lower[(i + 1) % nl]);
        hair.indices.insert(hair.indices.end(), {l0, l1, u0});
        ++i;
      } else {
        const uint32_t u1 = index(slice + 1, upper[(j + 1) % nu]);
        hair.indices.insert(hair.indices.end(), {l0, u1, u0});
        ++j;
      }
    }
  }
  // Orient counter-clockwise seen from outside (away from the hair's centre).
  glm::vec3 c(0.0f);
  for (const glm::vec3& p : points) c += p;
  c /= float(points.size());
  for (size_t t = 0; t + 2 < hair.indices.size(); t += 3) {
    const glm::vec3 &a = points[hair.indices[t]], &b = points[hair.indices[t + 1]], &d = points[hair.indices[t + 2]];
    if (glm::dot(glm::cross(b - a, d - a), (a + b + d) / 3.0f - c) < 0.0f)
      std::swap(hair.indices[t + 1], hair.indices[t + 2]);
  }
  return hair;
}

CylinderProjection hairCylinder(const HairMesh& hair, const CylinderProjection& headCylinder) {
  CylinderProjection c = headCylinder;
  float lo = 1e30f, hi = -1e30f, r = 0.0f;
  for (const glm::vec3& p : hair.points) {
    lo = std::min(lo, p.y);
    hi = std::max(hi, p.y);
    r = std::max(r, glm::length(glm::vec2(p.x, p.z) - c.axis));
  }
  const float margin = 0.02f * (hi - lo);
  c.yTop = hi + margin;
  c.yBottom = lo - margin;
  c.radiusMax = r * 1.02f + 1e-6f;
  return c;
}

TriangleMesh hairRenderMesh(const HairMesh& hair, const CylinderProjection& cylinder) {
  TriangleMesh mesh;
  for (const glm::vec3& p : hair.points) mesh.vertices.push_back({p, glm::vec3(0.0f), cylinder.uv(p)});
  mesh.indices = hair.indices;
  computeNormals(mesh);
  splitAtSeam(mesh, uint32_t(*hairPointIndex({26, 1})));  // the crown: where every u meets
  return mesh;
}

}  // namespace facestyler
