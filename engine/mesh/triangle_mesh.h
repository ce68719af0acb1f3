// An indexed triangle mesh with per-vertex normal and texture coordinate: the
// generic head, the hair, the eyes, and test shapes.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace facestyler {

struct Vertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  glm::vec2 uv{0.0f};
};
static_assert(sizeof(Vertex) == 32, "Vertex is uploaded as-is; keep it tightly packed");

struct TriangleMesh {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  // three per triangle, counter-clockwise seen from outside

  size_t triangleCount() const { return indices.size() / 3; }
};

// `more` added to `mesh`: its vertices after the mesh's, its triangles
// indexing them (one mesh of both, as the bake's occluders are).
void appendMesh(TriangleMesh& mesh, const TriangleMesh& more);

// Area-weighted vertex normals from the triangles.
void computeNormals(TriangleMesh& mesh);

// Axis-aligned cube centred at the origin, one texture square per face.
TriangleMesh makeCube(float size);

// Rectangle in the z = 0 plane facing +z, uv (0,0) at the top left.
TriangleMesh makeQuad(float width, float height);

}  // namespace facestyler
