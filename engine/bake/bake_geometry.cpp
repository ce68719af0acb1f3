#include "bake/internal/bake_geometry.h"

#include "shader_abi.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

namespace facestyler {
namespace {

constexpr uint32_t kViewsPerPass = FS_BAKE_VIEWS_PER_PASS;

enum Seen : uint32_t { Fully = 0, InPart = 1, Unseen = 2 };

struct Triangle {
  uint32_t seen;
  uint32_t group;  // index of its view set
  float depth;     // sum of the corners' cylinder depth
  uint32_t index;
};

}  // namespace

BakeGeometry buildBakeGeometry(const TriangleMesh& surface, const CylinderProjection& cylinder,
                               std::span<const ViewProjection> projections, const VertexWeights& weights,
                               float seenWeight, bool masked) {
  std::vector<uint32_t> sources;
  const std::vector<CylinderVertex> unrolled = unrollOntoCylinder(surface, cylinder, &sources);
  const size_t triangleCount = unrolled.size() / 3;

  // One vertex per mesh vertex and side of the seam (seam copies have u beyond [0, 1)).
  std::unordered_map<uint64_t, uint32_t> unique;
  std::vector<uint32_t> corner(unrolled.size());  // unrolled vertex -> unique vertex
  std::vector<size_t> firstUse;                   // unique vertex -> an unrolled vertex
  for (size_t k = 0; k < unrolled.size(); ++k) {
    const auto side = int64_t(std::floor(unrolled[k].cylinder.x)) + 1;  // 0, 1 or 2
    const uint64_t key = uint64_t(sources[k]) * 4 + uint64_t(side);
    const auto [it, added] = unique.try_emplace(key, uint32_t(firstUse.size()));
    if (added) firstUse.push_back(k);
    corner[k] = it->second;
  }
  auto vertex = [&](size_t k, std::span<const uint32_t> views) {
    BakeVertex v{};
    const uint32_t src = sources[k];
    for (int a = 0; a < 3; ++a) {
      v.cylinder[a] = unrolled[k].cylinder[a];
      v.normal[a] = unrolled[k].normal[a];
    }
    v.cylinder[3] = weights.total[src];
    for (size_t j = 0; j < views.size(); ++j) {
      const glm::vec2 uv = projections[views[j]].textureCoordinate(unrolled[k].position);
      v.uv[j / 2][(j % 2) * 2] = uv.x;
      v.uv[j / 2][(j % 2) * 2 + 1] = uv.y;
      v.weight[j / 4][j % 4] = weights.at(src, views[j]);
    }
    return v;
  };

  // Each triangle: how well it was seen, by which views, how deep.
  std::map<std::vector<uint32_t>, uint32_t> groupOf;
  std::vector<const std::vector<uint32_t>*> groupViews;
  std::vector<Triangle> triangles(triangleCount);
  bool fitsOnePass = true;
  std::vector<uint32_t> views;
  for (size_t t = 0; t < triangleCount; ++t) {
    int seen = 0, any = 0;
    float depth = 0.0f;
    views.clear();
    for (size_t c = 0; c < 3; ++c) {
      const size_t k = 3 * t + c;
      const float total = weights.total[sources[k]];
      seen += total >= seenWeight;
      any += total > 0.0f;
      depth += unrolled[k].cylinder.z;
      for (uint32_t i = 0; i < projections.size(); ++i)
        if (weights.at(sources[k], i) > 0.0f) views.push_back(i);
    }
    std::sort(views.begin(), views.end());
    views.erase(std::unique(views.begin(), views.end()), views.end());
    fitsOnePass = fitsOnePass && views.size() <= kViewsPerPass;
    auto it = groupOf.find(views);
    if (it == groupOf.end()) {
      it = groupOf.emplace(views, uint32_t(groupViews.size())).first;
      groupViews.push_back(&it->first);
    }
    // With masked photographs no triangle is sure to be seen: any texel may fall on the background.
    triangles[t] = {seen == 3 && !masked ? Fully : any > 0 ? InPart : Unseen, it->second, depth, uint32_t(t)};
  }

  BakeGeometry g;
  // All views, in passes of 8, nearest first.
  std::vector<Triangle> byDepth = triangles;
  std::sort(byDepth.begin(), byDepth.end(), [](const Triangle& a, const Triangle& b) { return a.depth < b.depth; });
  for (const Triangle& t : byDepth)
    for (size_t c = 0; c < 3; ++c) g.indices.push_back(corner[3 * size_t(t.index) + c]);
  g.allIndexCount = uint32_t(g.indices.size());
  g.allPassVertices = uint32_t(firstUse.size());
  const auto passes = uint32_t((projections.size() + kViewsPerPass - 1) / kViewsPerPass);
  for (uint32_t p = 0; p < passes; ++p) {
    std::vector<uint32_t> passViews;
    for (uint32_t i = p * kViewsPerPass; i < std::min<size_t>(projections.size(), (p + 1) * kViewsPerPass); ++i)
      passViews.push_back(i);
    for (size_t k : firstUse) g.vertices.push_back(vertex(k, passViews));
  }
  g.onePass = fitsOnePass;
  if (!g.onePass) return g;

  // One draw per (how seen, view set), each nearest first.
  std::sort(triangles.begin(), triangles.end(), [](const Triangle& a, const Triangle& b) {
    if (a.seen != b.seen) return a.seen < b.seen;
    if (a.group != b.group) return a.group < b.group;
    return a.depth < b.depth;
  });
  std::vector<uint32_t> local(firstUse.size(), UINT32_MAX);  // unique vertex -> its index in the draw
  for (size_t begin = 0; begin < triangles.size();) {
    size_t end = begin;
    while (end < triangles.size() && triangles[end].seen == triangles[begin].seen &&
           triangles[end].group == triangles[begin].group)
      ++end;
    BakeDraw draw;
    draw.views = *groupViews[triangles[begin].group];
    draw.fill = triangles[begin].seen != Fully;
    draw.firstIndex = uint32_t(g.indices.size());
    draw.vertexOffset = int32_t(g.vertices.size());
    std::vector<uint32_t> used;
    for (size_t i = begin; i < end; ++i)
      for (size_t c = 0; c < 3; ++c) {
        const size_t k = 3 * size_t(triangles[i].index) + c;
        uint32_t& slot = local[corner[k]];
        if (slot == UINT32_MAX) {
          slot = uint32_t(g.vertices.size()) - uint32_t(draw.vertexOffset);
          used.push_back(corner[k]);
          g.vertices.push_back(vertex(k, draw.views));
        }
        g.indices.push_back(slot);
      }
    for (uint32_t u : used) local[u] = UINT32_MAX;
    draw.indexCount = uint32_t(g.indices.size()) - draw.firstIndex;
    g.draws.push_back(std::move(draw));
    begin = end;
  }
  return g;
}

}  // namespace facestyler
