#include "projection/cylinder.h"

#include "mesh/mesh_ops.h"

#include <array>
#include <cmath>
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

bool crossesSeam(float u0, float u1, float u2) { return std::max({u0, u1, u2}) - std::min({u0, u1, u2}) > 0.5f; }

void splitAtSeam(TriangleMesh& mesh, std::optional<uint32_t> pole, const std::function<void(uint32_t)>& copied) {
  const auto original = uint32_t(mesh.vertices.size());
  std::vector<uint32_t> shifted(original, UINT32_MAX);  // a vertex -> its copy at u + 1
  auto copyOf = [&](uint32_t v) {
    mesh.vertices.push_back(mesh.vertices[v]);
    if (copied) copied(v);
    return uint32_t(mesh.vertices.size() - 1);
  };
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    uint32_t* tri = &mesh.indices[t];
    if (pole)
      for (int k = 0; k < 3; ++k)
        if (tri[k] == *pole) {
          const uint32_t copy = copyOf(*pole);
          float ua = mesh.vertices[tri[(k + 1) % 3]].uv.x, ub = mesh.vertices[tri[(k + 2) % 3]].uv.x;
          if (std::abs(ua - ub) > 0.5f) (ua < ub ? ua : ub) += 1.0f;
          mesh.vertices[copy].uv.x = 0.5f * (ua + ub);
          tri[k] = copy;
        }
    if (!crossesSeam(mesh.vertices[tri[0]].uv.x, mesh.vertices[tri[1]].uv.x, mesh.vertices[tri[2]].uv.x)) continue;
    for (int k = 0; k < 3; ++k) {
      // A pole's copy lies between its neighbours, past the seam already.
      if (tri[k] >= original || mesh.vertices[tri[k]].uv.x >= 0.5f) continue;
      if (shifted[tri[k]] == UINT32_MAX) {
        const uint32_t copy = copyOf(tri[k]);
        mesh.vertices[copy].uv.x += 1.0f;
        shifted[tri[k]] = copy;
      }
      tri[k] = shifted[tri[k]];
    }
  }
}

std::vector<CylinderVertex> unrollOntoCylinder(const TriangleMesh& mesh, const CylinderProjection& cylinder,
                                               std::vector<uint32_t>* sources) {
  std::vector<CylinderVertex> out;
  out.reserve(mesh.indices.size() + 64);
  if (sources) sources->clear();
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    std::array<CylinderVertex, 3> tri;
    for (int k = 0; k < 3; ++k) {
      const Vertex& v = mesh.vertices[mesh.indices[t + size_t(k)]];
      tri[size_t(k)] = {v.position, v.normal, cylinder.project(v.position)};
    }
    drawAcrossSeam(
        tri, [](CylinderVertex& v) -> float& { return v.cylinder.x; },
        [&](const std::array<CylinderVertex, 3>& whole) {
          out.insert(out.end(), whole.begin(), whole.end());
          if (sources)
            for (int k = 0; k < 3; ++k) sources->push_back(mesh.indices[t + size_t(k)]);
        });
  }
  return out;
}

TriangleMesh withCylinderUvs(const TriangleMesh& mesh, const CylinderProjection& cylinder) {
  TriangleMesh out = mesh;
  for (Vertex& v : out.vertices) v.uv = cylinder.uv(v.position);
  splitAtSeam(out);
  return out;
}

}  // namespace facestyler
