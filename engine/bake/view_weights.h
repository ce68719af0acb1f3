// Per-vertex, per-view texture weights (thesis 4.3.3): how much each
// photograph contributes to each vertex, from the angle between its normal and
// the view direction, from its visibility in that view (the view's depth map,
// rendered on the GPU: the far side of the nose gets nothing from the other
// side's photo) and from the image bounds; normalised to sum to one.
#pragma once

#include "projection/view_projection.h"
#include "mesh/triangle_mesh.h"

#include <span>
#include <vector>

namespace facestyler {

// A view's depth map as read back: clip z of the nearest surface per texel.
struct DepthMap {
  uint32_t size = 0;
  std::vector<float> depth;       // size * size, row 0 = image top
  glm::mat4 clipFromModel{1.0f};  // the projection it was rendered with
  float depthAt(glm::vec2 clipXy) const;  // nearest texel, 1 (far) outside
};

struct VertexWeights {
  size_t views = 0;
  std::vector<float> weight;  // vertex-major: weight[v * views + i], each row sums to 1 (or all 0)
  std::vector<float> total;   // per vertex: sum of the raw weights (how well any view saw it)
  float at(size_t vertex, size_t view) const { return weight[vertex * views + view]; }
};

// Raw weight of one view for a point with normal `n` (facing^2 x image-bounds fade).
float rawViewWeight(const ViewProjection& view, const glm::vec3& p, const glm::vec3& n, float edgeFalloff);

// `depthBias` in clip-depth units: a vertex is visible if the depth map's
// nearest surface at its position is no nearer than its own depth minus the bias.
VertexWeights computeVertexWeights(const TriangleMesh& mesh, std::span<const ViewProjection> views,
                                   std::span<const DepthMap> depthMaps, float edgeFalloff, float depthBias);

}  // namespace facestyler
