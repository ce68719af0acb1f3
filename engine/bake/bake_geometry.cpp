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

// The surface unrolled: one vertex per mesh vertex and side of the seam
// (seam copies have u beyond [0, 1)).
struct Unrolled {
  std::vector<CylinderVertex> vertices;  // three a triangle
  std::vector<uint32_t> sources;         // unrolled vertex -> mesh vertex
  std::vector<uint32_t> corner;          // unrolled vertex -> unique vertex
  std::vector<size_t> firstUse;          // unique vertex -> an unrolled vertex
};

Unrolled unroll(const TriangleMesh& surface, const CylinderProjection& cylinder) {
  Unrolled u;
  u.vertices = unrollOntoCylinder(surface, cylinder, &u.sources);
  std::unordered_map<uint64_t, uint32_t> unique;
  u.corner.resize(u.vertices.size());
  for (size_t k = 0; k < u.vertices.size(); ++k) {
    const auto side = int64_t(std::floor(u.vertices[k].cylinder.x)) + 1;  // 0, 1 or 2
    const uint64_t key = uint64_t(u.sources[k]) * 4 + uint64_t(side);
    const auto [it, added] = unique.try_emplace(key, uint32_t(u.firstUse.size()));
    if (added) u.firstUse.push_back(k);
    u.corner[k] = it->second;
  }
  return u;
}

// Unrolled vertex `k` as a draw with `views` sees it: its place on the
// cylinder, its normal, its texture coordinate and weight in each view.
BakeVertex bakeVertex(const Unrolled& u, size_t k, std::span<const uint32_t> views,
                      std::span<const ViewProjection> projections, const VertexWeights& weights) {
  BakeVertex v{};
  const uint32_t src = u.sources[k];
  for (int a = 0; a < 3; ++a) {
    v.cylinder[a] = u.vertices[k].cylinder[a];
    v.normal[a] = u.vertices[k].normal[a];
  }
  v.cylinder[3] = weights.total[src];
  for (size_t j = 0; j < views.size(); ++j) {
    const glm::vec2 uv = projections[views[j]].textureCoordinate(u.vertices[k].position);
    v.uv[j / 2][(j % 2) * 2] = uv.x;
    v.uv[j / 2][(j % 2) * 2 + 1] = uv.y;
    v.weight[j / 4][j % 4] = weights.at(src, views[j]);
  }
  return v;
}

// Each triangle: how well it was seen, by which views (a view set a group), how deep.
struct Classified {
  std::vector<Triangle> triangles;
  std::map<std::vector<uint32_t>, uint32_t> groupOf;
  std::vector<const std::vector<uint32_t>*> groupViews;
  bool fitsOnePass = true;
};

Classified classify(const Unrolled& u, size_t viewCount, const VertexWeights& weights, float seenWeight, bool masked) {
  Classified out;
  const size_t triangleCount = u.vertices.size() / 3;
  out.triangles.resize(triangleCount);
  std::vector<uint32_t> views;
  for (size_t t = 0; t < triangleCount; ++t) {
    int seen = 0, any = 0;
    float depth = 0.0f;
    views.clear();
    for (size_t c = 0; c < 3; ++c) {
      const size_t k = 3 * t + c;
      const float total = weights.total[u.sources[k]];
      seen += total >= seenWeight;
      any += total > 0.0f;
      depth += u.vertices[k].cylinder.z;
      for (uint32_t i = 0; i < viewCount; ++i)
        if (weights.at(u.sources[k], i) > 0.0f) views.push_back(i);
    }
    std::sort(views.begin(), views.end());
    views.erase(std::unique(views.begin(), views.end()), views.end());
    out.fitsOnePass = out.fitsOnePass && views.size() <= kViewsPerPass;
    auto it = out.groupOf.find(views);
    if (it == out.groupOf.end()) {
      it = out.groupOf.emplace(views, uint32_t(out.groupViews.size())).first;
      out.groupViews.push_back(&it->first);
    }
    // With masked photographs no triangle is sure to be seen: any texel may fall on the background.
    out.triangles[t] = {seen == 3 && !masked ? Fully : any > 0 ? InPart : Unseen, it->second, depth, uint32_t(t)};
  }
  return out;
}

// One draw per (how seen, view set), each nearest first.
void groupedDraws(BakeGeometry& g, const Unrolled& u, Classified& c, std::span<const ViewProjection> projections,
                  const VertexWeights& weights) {
  std::vector<Triangle>& triangles = c.triangles;
  std::sort(triangles.begin(), triangles.end(), [](const Triangle& a, const Triangle& b) {
    if (a.seen != b.seen) return a.seen < b.seen;
    if (a.group != b.group) return a.group < b.group;
    return a.depth < b.depth;
  });
  std::vector<uint32_t> local(u.firstUse.size(), UINT32_MAX);  // unique vertex -> its index in the draw
  for (size_t begin = 0; begin < triangles.size();) {
    size_t end = begin;
    while (end < triangles.size() && triangles[end].seen == triangles[begin].seen &&
           triangles[end].group == triangles[begin].group)
      ++end;
    BakeDraw draw;
    draw.views = *c.groupViews[triangles[begin].group];
    draw.fill = triangles[begin].seen != Fully;
    draw.firstIndex = uint32_t(g.indices.size());
    draw.vertexOffset = int32_t(g.vertices.size());
    std::vector<uint32_t> used;
    for (size_t i = begin; i < end; ++i)
      for (size_t corner = 0; corner < 3; ++corner) {
        const size_t k = 3 * size_t(triangles[i].index) + corner;
        uint32_t& slot = local[u.corner[k]];
        if (slot == UINT32_MAX) {
          slot = uint32_t(g.vertices.size()) - uint32_t(draw.vertexOffset);
          used.push_back(u.corner[k]);
          g.vertices.push_back(bakeVertex(u, k, draw.views, projections, weights));
        }
        g.indices.push_back(slot);
      }
    for (const uint32_t v : used) local[v] = UINT32_MAX;
    draw.indexCount = uint32_t(g.indices.size()) - draw.firstIndex;
    g.draws.push_back(std::move(draw));
    begin = end;
  }
}

}  // namespace

BakeGeometry buildBakeGeometry(const TriangleMesh& surface, const CylinderProjection& cylinder,
                               std::span<const ViewProjection> projections, const VertexWeights& weights,
                               float seenWeight, bool masked) {
  const Unrolled u = unroll(surface, cylinder);
  Classified c = classify(u, projections.size(), weights, seenWeight, masked);

  BakeGeometry g;
  // All views, in passes of 8, nearest first.
  std::vector<Triangle> byDepth = c.triangles;
  std::sort(byDepth.begin(), byDepth.end(), [](const Triangle& a, const Triangle& b) { return a.depth < b.depth; });
  for (const Triangle& t : byDepth)
    for (size_t k = 0; k < 3; ++k) g.indices.push_back(u.corner[3 * size_t(t.index) + k]);
  g.allIndexCount = uint32_t(g.indices.size());
  g.allPassVertices = uint32_t(u.firstUse.size());
  const auto passes = uint32_t((projections.size() + kViewsPerPass - 1) / kViewsPerPass);
  for (uint32_t p = 0; p < passes; ++p) {
    std::vector<uint32_t> passViews;
    for (uint32_t i = p * kViewsPerPass; i < std::min<size_t>(projections.size(), (p + 1) * kViewsPerPass); ++i)
      passViews.push_back(i);
    for (size_t k : u.firstUse) g.vertices.push_back(bakeVertex(u, k, passViews, projections, weights));
  }
  g.onePass = c.fitsOnePass;
  if (g.onePass) groupedDraws(g, u, c, projections, weights);
  return g;
}

}  // namespace facestyler
