#include "mesh/triangle_mesh.h"

#include <array>

namespace facestyler {

void appendMesh(TriangleMesh& mesh, const TriangleMesh& more) {
  const auto base = uint32_t(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), more.vertices.begin(), more.vertices.end());
  mesh.indices.reserve(mesh.indices.size() + more.indices.size());
  for (const uint32_t i : more.indices) mesh.indices.push_back(base + i);
}

void computeNormals(TriangleMesh& mesh) {
  for (Vertex& v : mesh.vertices) v.normal = glm::vec3(0.0f);
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    Vertex& a = mesh.vertices[mesh.indices[t]];
    Vertex& b = mesh.vertices[mesh.indices[t + 1]];
    Vertex& c = mesh.vertices[mesh.indices[t + 2]];
    const glm::vec3 n = glm::cross(b.position - a.position, c.position - a.position);  // |n| = 2 * area
    a.normal += n;
    b.normal += n;
    c.normal += n;
  }
  for (Vertex& v : mesh.vertices) {
    const float len = glm::length(v.normal);
    v.normal = len > 0.0f ? v.normal / len : glm::vec3(0.0f, 0.0f, 1.0f);
  }
}

TriangleMesh makeCube(float size) {
  const float h = size * 0.5f;
  // For each face: normal, and two in-plane axes (u to the right, v up) as seen from outside.
  const std::array<std::array<glm::vec3, 3>, 6> faces{{
      {glm::vec3(0, 0, 1), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)},
      {glm::vec3(0, 0, -1), glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0)},
      {glm::vec3(1, 0, 0), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0)},
      {glm::vec3(-1, 0, 0), glm::vec3(0, 0, 1), glm::vec3(0, 1, 0)},
      {glm::vec3(0, 1, 0), glm::vec3(1, 0, 0), glm::vec3(0, 0, -1)},
      {glm::vec3(0, -1, 0), glm::vec3(1, 0, 0), glm::vec3(0, 0, 1)},
  }};
  TriangleMesh mesh;
  for (const auto& f : faces) {
    const auto base = std::uint32_t(mesh.vertices.size());
    const std::array<glm::vec2, 4> corners{glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)};
    for (const glm::vec2& c : corners) {
      Vertex v;
      v.position = (f[0] + f[1] * c.x + f[2] * c.y) * h;
      v.normal = f[0];
      v.uv = glm::vec2((c.x + 1) * 0.5f, 1.0f - (c.y + 1) * 0.5f);
      mesh.vertices.push_back(v);
    }
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
  }
  return mesh;
}

TriangleMesh makeQuad(float width, float height) {
  TriangleMesh mesh;
  const float w = width * 0.5f, h = height * 0.5f;
  mesh.vertices = {
      {{-w, -h, 0}, {0, 0, 1}, {0, 1}},
      {{w, -h, 0}, {0, 0, 1}, {1, 1}},
      {{w, h, 0}, {0, 0, 1}, {1, 0}},
      {{-w, h, 0}, {0, 0, 1}, {0, 0}},
  };
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

}  // namespace facestyler
