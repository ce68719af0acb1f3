// A mesh rasterized into its cylinder map on the CPU, as the bake draws it
// (the outermost surface of each texel wins): per texel the mesh triangle and
// barycentric coordinates, so any per-vertex quantity (normal, region) can be
// read per texel. Texel (x, y) is (u, v) = ((x + 0.5) / size, (y + 0.5) / size).
#pragma once

#include "mesh/triangle_mesh.h"
#include "projection/cylinder.h"

#include <cstdint>
#include <vector>

namespace facestyler {

struct CylinderRaster {
  int size = 0;
  std::vector<int32_t> triangle;  // first index of the triangle in mesh.indices / 3, or -1 (no surface)
  std::vector<glm::vec3> bary;    // weights of its three corners

  // The texel's interpolated unit normal (or (0, 0, 0) where no surface).
  glm::vec3 normal(const TriangleMesh& mesh, size_t texel) const;
  // A per-vertex value (one a vertex of `mesh`) interpolated at the texel (0 where no surface).
  float interpolate(const TriangleMesh& mesh, const std::vector<float>& values, size_t texel) const;
  // The corner of the texel's triangle with the largest weight (or -1).
  int64_t nearestVertex(const TriangleMesh& mesh, size_t texel) const;
};

CylinderRaster rasterizeOnCylinder(const TriangleMesh& mesh, const CylinderProjection& cylinder, int size);

}  // namespace facestyler
