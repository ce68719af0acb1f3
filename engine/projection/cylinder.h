// The cylinder the head is unrolled onto (thesis 4.3.4): vertical axis through
// the head, u = angle (the face at u = 0.5, the person's left towards u = 1,
// the seam at the back), v = height (0 at the top), depth = 1 - r / rMax so
// the outermost surface (the nose tip) is nearest.
#pragma once

#include "mesh/triangle_mesh.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace facestyler {

struct CylinderProjection {
  glm::vec2 axis{0.0f};  // (x, z) of the vertical axis
  float yTop = 1.0f;
  float yBottom = 0.0f;
  float radiusMax = 1.0f;

  glm::vec3 project(const glm::vec3& p) const;  // (u, v, depth)
  glm::vec2 uv(const glm::vec3& p) const { return glm::vec2(project(p)); }

  // Fits the axis through the middle of the mesh and its extent with a margin.
  static CylinderProjection fit(const TriangleMesh& mesh, float margin = 0.02f);
};

// The seam, one rule for every mesh on the cylinder: a triangle whose u spans
// more than half the turn crosses it, and its vertices under u = 0.5 belong
// past u = 1.
bool crossesSeam(float u0, float u1, float u2);

// A triangle drawn whole on the cylinder: `draw(tri)` once, or, when it
// crosses the seam, twice: lifted past u = 1, then shifted back by 1.
// `u(vertex)` is a vertex's u, as a reference.
template <class V, class U, class Draw>
void drawAcrossSeam(std::array<V, 3> tri, U&& u, Draw&& draw) {
  if (!crossesSeam(u(tri[0]), u(tri[1]), u(tri[2]))) {
    draw(tri);
    return;
  }
  for (V& v : tri)
    if (u(v) < 0.5f) u(v) += 1.0f;
  draw(tri);
  for (V& v : tri) u(v) -= 1.0f;
  draw(tri);
}

// `mesh` (uv already on the cylinder) split at the seam: each triangle that
// crosses it takes a copy of its vertices under it, at u + 1 (one copy a
// vertex, shared), so u runs past 1 instead of wrapping (sample with REPEAT
// in u). `pole` (a crown, where every u meets) gets a copy of its own in each
// of its triangles, its u between the other two. `copied(source)` hears each
// copy as it is appended.
void splitAtSeam(TriangleMesh& mesh, std::optional<uint32_t> pole = std::nullopt,
                 const std::function<void(uint32_t source)>& copied = {});

// A vertex of the mesh drawn into the cylinder map.
struct CylinderVertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec3 cylinder;  // u, v, depth
};
static_assert(sizeof(CylinderVertex) == 36);

// Triangle list of `mesh` on the cylinder. A triangle crossing the seam is
// emitted twice, shifted by +-1 in u, so each copy is whole on one side.
// `sources` (optional) receives, per output vertex, the index of its mesh vertex.
std::vector<CylinderVertex> unrollOntoCylinder(const TriangleMesh& mesh, const CylinderProjection& cylinder,
                                               std::vector<uint32_t>* sources = nullptr);

// `mesh` with uv = cylinder coordinates, vertices of seam triangles duplicated
// so u runs past 1 instead of wrapping (sample with REPEAT in u).
TriangleMesh withCylinderUvs(const TriangleMesh& mesh, const CylinderProjection& cylinder);

}  // namespace facestyler
