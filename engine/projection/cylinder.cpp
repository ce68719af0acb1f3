#include "projection/cylinder.h"

#include "mesh/mesh_ops.h"

#include <array>
#include <cmath>
#include <map>
#include <numbers>

namespace facestyler {

glm::vec3 CylinderProjection::project(const glm::vec3& p) const {
  const glm::vec2 d(p.x - axis.x, p.z - axis.y);
  const float u = 0.5f + std::atan2(d.x, d.y) / (2.0f * std::numbers::pi_v<float>);
  const float v = (yTop - p.y) / (yTop - yBottom);
  const float depth = 1.0f - glm::length(d) / radiusMax;
  return {u, v, std::clamp(depth, 0.0f, 1.0f)};
}

CylinderProjection CylinderProjection::fit(const TriangleMesh& mesh, float margin) {
  const Bounds b = boundsOf(mesh);
  CylinderProjection c;
  c.axis = {b.center().x, b.center().z};
  const float height = b.size().y;
  c.yTop = b.max.y + margin * height;
  c.yBottom = b.min.y - margin * height;
  float r = 0.0f;
  for (const Vertex& v : mesh.vertices) r = std::max(r, glm::length(glm::vec2(v.position.x, v.position.z) - c.axis));
  c.radiusMax = r * (1.0f + margin) + 1e-6f;
  return c;
}

std::vector<CylinderVertex> unrollOntoCylinder(const TriangleMesh& mesh, const CylinderProjection& cylinder,
                                               std::vector<uint32_t>* sources) {
  std::vector<CylinderVertex> out;
  out.reserve(mesh.indices.size() + 64);
  if (sources) sources->clear();
  auto emit = [&](const std::array<CylinderVertex, 3>& tri, size_t t) {
    out.insert(out.end(), tri.begin(), tri.end());
    if (sources)
      for (int k = 0; k < 3; ++k) sources->push_back(mesh.indices[t + size_t(k)]);
  };
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    std::array<CylinderVertex, 3> tri;
    float lo = 2.0f, hi = -1.0f;
    for (int k = 0; k < 3; ++k) {
      const Vertex& v = mesh.vertices[mesh.indices[t + size_t(k)]];
      tri[size_t(k)] = {v.position, v.normal, cylinder.project(v.position)};
      lo = std::min(lo, tri[size_t(k)].cylinder.x);
      hi = std::max(hi, tri[size_t(k)].cylinder.x);
    }
    if (hi - lo <= 0.5f) {
      emit(tri, t);
      continue;
    }
    for (CylinderVertex& v : tri)
      if (v.cylinder.x < 0.5f) v.cylinder.x += 1.0f;
    emit(tri, t);
    for (CylinderVertex& v : tri) v.cylinder.x -= 1.0f;
    emit(tri, t);
  }
  return out;
}

TriangleMesh withCylinderUvs(const TriangleMesh& mesh, const CylinderProjection& cylinder) {
  TriangleMesh out = mesh;
  for (Vertex& v : out.vertices) v.uv = cylinder.uv(v.position);
  std::map<uint32_t, uint32_t> shifted;  // original vertex -> its copy with u + 1
  for (size_t t = 0; t + 2 < out.indices.size(); t += 3) {
    float lo = 2.0f, hi = -1.0f;
    for (int k = 0; k < 3; ++k) {
      const float u = out.vertices[out.indices[t + size_t(k)]].uv.x;
      lo = std::min(lo, u);
      hi = std::max(hi, u);
    }
    if (hi - lo <= 0.5f) continue;
    for (int k = 0; k < 3; ++k) {
      uint32_t& index = out.indices[t + size_t(k)];
      if (out.vertices[index].uv.x >= 0.5f) continue;
      auto [it, inserted] = shifted.try_emplace(index, uint32_t(out.vertices.size()));
      if (inserted) {
        Vertex copy = out.vertices[index];
        copy.uv.x += 1.0f;
        out.vertices.push_back(copy);
      }
      index = it->second;
    }
  }
  return out;
}

}  // namespace facestyler
