// Mesh clean-up and queries used when preparing a generic head.
#pragma once

#include "mesh/triangle_mesh.h"

#include <functional>
#include <vector>

namespace facestyler {

// Merges vertices closer than `epsilon` (UV seams split vertices that are one
// point on the surface). Keeps the first vertex's UV; drops degenerate triangles.
// `remap` (optional) receives old index -> new index. Vertices at one of the
// `keepApart` positions are never merged (a slit whose two sides coincide:
// the lip line of a closed mouth).
TriangleMesh weldVertices(const TriangleMesh& mesh, float epsilon, std::vector<uint32_t>* remap = nullptr,
                          const std::vector<glm::vec3>& keepApart = {});

// Keeps triangles whose three vertices satisfy `keep`; compacts the vertices.
// `kept` (optional) receives new index -> old index.
TriangleMesh extractTriangles(const TriangleMesh& mesh, const std::function<bool(const Vertex&)>& keep,
                              std::vector<uint32_t>* kept = nullptr);

// Drops every triangle not connected (through shared vertices) to the largest
// connected part; returns how many were dropped. Vertices stay (unreferenced).
size_t keepLargestComponent(TriangleMesh& mesh);

// Closed loops of boundary edges (edges used by one triangle), each as vertex indices.
std::vector<std::vector<uint32_t>> boundaryLoops(const TriangleMesh& mesh);

// Triangles whose geometric normal points against the average of its vertex
// normals or against `reference` orientation: counts folded triangles after a
// deformation (compare each triangle's normal before and after).
size_t countFlippedTriangles(const TriangleMesh& before, const TriangleMesh& after);

struct Bounds {
  glm::vec3 min{1e30f};
  glm::vec3 max{-1e30f};
  void add(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  glm::vec3 center() const { return (min + max) * 0.5f; }
  glm::vec3 size() const { return max - min; }
};
Bounds boundsOf(const TriangleMesh& mesh);

}  // namespace facestyler
