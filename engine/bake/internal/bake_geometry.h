// The mesh as the bake draws it: unrolled onto the cylinder, indexed (lavapipe
// shades each vertex once), each vertex carrying its texture coordinate in and
// weight for the views it is drawn with.
//
// Two layouts in one vertex and index buffer:
// - all views, in passes of 8 (FS_BAKE_VIEWS_PER_PASS): for the pre-bake, and
//   for the map when some triangle is seen by more than 8 views;
// - one draw per group of triangles seen by the same views, so each texel
//   samples only the photographs that contribute to it (the weight of the
//   others is zero at all three corners, so dropping them is exact). Groups:
//   fully seen (no fill), seen in part (fading into the fill), unseen (fill
//   only); with masked photographs nothing counts as fully seen. Triangles come nearest first within a group, so the depth test
//   rejects the layers behind (lips, ears) before they are shaded.
#pragma once

#include "bake/internal/bake_pipelines.h"
#include "projection/cylinder.h"
#include "projection/view_projection.h"
#include "bake/view_weights.h"

#include <cstdint>
#include <span>
#include <vector>

namespace facestyler {

struct BakeDraw {
  uint32_t firstIndex = 0, indexCount = 0;
  int32_t vertexOffset = 0;
  std::vector<uint32_t> views;  // the views this draw samples, in vertex slot order (at most 8)
  bool fill = false;            // some corner is not fully seen: fade into the filled pre-bake
};

struct BakeGeometry {
  std::vector<BakeVertex> vertices;
  std::vector<uint32_t> indices;
  // All views: indices [0, allIndexCount), pass p's vertices at p * allPassVertices.
  uint32_t allIndexCount = 0;
  uint32_t allPassVertices = 0;
  // Every triangle is seen by at most 8 views: the map is drawn in one pass, from `draws`.
  bool onePass = true;
  std::vector<BakeDraw> draws;  // per view set, fully seen groups first
};

BakeGeometry buildBakeGeometry(const TriangleMesh& surface, const CylinderProjection& cylinder,
                               std::span<const ViewProjection> projections, const VertexWeights& weights,
                               float seenWeight, bool masked = false);

}  // namespace facestyler
