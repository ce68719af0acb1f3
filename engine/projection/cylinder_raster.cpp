#include "projection/cylinder_raster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace facestyler {

glm::vec3 CylinderRaster::normal(const TriangleMesh& mesh, size_t texel) const {
  const int32_t t = triangle[texel];
  if (t < 0) return glm::vec3(0.0f);
  glm::vec3 n(0.0f);
  for (int k = 0; k < 3; ++k) n += bary[texel][k] * mesh.vertices[mesh.indices[3 * size_t(t) + size_t(k)]].normal;
  const float l = glm::length(n);
  return l > 1e-8f ? n / l : glm::vec3(0.0f);
}

float CylinderRaster::interpolate(const TriangleMesh& mesh, const std::vector<float>& values, size_t texel) const {
  const int32_t t = triangle[texel];
  if (t < 0) return 0.0f;
  float v = 0.0f;
  for (int k = 0; k < 3; ++k) v += bary[texel][k] * values[mesh.indices[3 * size_t(t) + size_t(k)]];
  return v;
}

int64_t CylinderRaster::nearestVertex(const TriangleMesh& mesh, size_t texel) const {
  const int32_t t = triangle[texel];
  if (t < 0) return -1;
  const glm::vec3& b = bary[texel];
  const int k = b.x >= b.y && b.x >= b.z ? 0 : b.y >= b.z ? 1 : 2;
  return int64_t(mesh.indices[3 * size_t(t) + size_t(k)]);
}

CylinderRaster rasterizeOnCylinder(const TriangleMesh& mesh, const CylinderProjection& cylinder, int size) {
  CylinderRaster r;
  r.size = size;
  const auto n = size_t(size) * size_t(size);
  r.triangle.assign(n, -1);
  r.bary.assign(n, glm::vec3(0.0f));
  std::vector<float> depth(n, std::numeric_limits<float>::infinity());
  const float s = float(size);
  auto draw = [&](const std::array<glm::vec3, 3>& q, int32_t meshTriangle) {
    const glm::vec2 a(q[0]), b(q[1]), c(q[2]);
    const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (std::abs(area) < 1e-14f) return;
    const int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x}) * s - 0.5f)));
    const int x1 = std::min(size - 1, int(std::ceil(std::max({a.x, b.x, c.x}) * s - 0.5f)));
    const int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y}) * s - 0.5f)));
    const int y1 = std::min(size - 1, int(std::ceil(std::max({a.y, b.y, c.y}) * s - 0.5f)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const glm::vec2 p((float(x) + 0.5f) / s, (float(y) + 0.5f) / s);
        const float w1 = ((p.x - a.x) * (c.y - a.y) - (p.y - a.y) * (c.x - a.x)) / area;
        const float w2 = ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / area;
        const float w0 = 1.0f - w1 - w2;
        if (w0 < -1e-6f || w1 < -1e-6f || w2 < -1e-6f) continue;
        const size_t i = size_t(y) * size_t(size) + size_t(x);
        const float d = w0 * q[0].z + w1 * q[1].z + w2 * q[2].z;
        if (d >= depth[i]) continue;
        depth[i] = d;
        r.triangle[i] = meshTriangle;
        r.bary[i] = glm::vec3(w0, w1, w2);
      }
  };
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    std::array<glm::vec3, 3> q;
    for (int k = 0; k < 3; ++k) q[size_t(k)] = cylinder.project(mesh.vertices[mesh.indices[t + size_t(k)]].position);
    const auto index = int32_t(t / 3);
    drawAcrossSeam(
        q, [](glm::vec3& v) -> float& { return v.x; },
        [&](const std::array<glm::vec3, 3>& whole) { draw(whole, index); });
  }
  return r;
}

}  // namespace facestyler
