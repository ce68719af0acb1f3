#include "pipeline/map_finish.h"

#include "lighting/sh.h"
#include "projection/cylinder_raster.h"

#include <algorithm>
#include <cmath>

namespace facestyler {
namespace {

bool lendsDetail(Region r) {
  return r == Region::Forehead || r == Region::LeftCheek || r == Region::RightCheek || r == Region::Jaw;
}

// The rasterized surface's resolution: normals and regions vary slowly.
constexpr int kRasterSide = 1024;
// The cover's (the hair's reach over the scalp).
constexpr int kCoverSide = 512;

// How much of each texel of the surface's cylinder map `cover` lies over:
// its `edge` (0 on its rim, 1 a band inside), eased.
CompletionCover coverOf(const TriangleMesh& cover, const std::vector<float>& edge, const CylinderProjection& cylinder,
                        glm::vec3 colour) {
  CompletionCover out;
  if (edge.size() != cover.vertices.size()) return out;
  const CylinderRaster raster = rasterizeOnCylinder(cover, cylinder, kCoverSide);
  out.size = kCoverSide;
  out.colour = colour;
  out.weight.assign(size_t(kCoverSide) * size_t(kCoverSide), 0.0f);
  for (size_t i = 0; i < out.weight.size(); ++i) {
    if (raster.triangle[i] < 0) continue;
    const float x = std::clamp(raster.interpolate(cover, edge, i), 0.0f, 1.0f);
    out.weight[i] = x * x * (3.0f - 2.0f * x);
  }
  return out;
}

// Value noise in [0, 1] on a lattice `fu` x `fv` cells over the unit square, periodic in u.
float valueNoise(float u, float v, int fu, int fv, uint32_t seed) {
  auto hash = [&](int i, int j) {
    uint32_t h = uint32_t((i % fu + fu) % fu) * 73856093u ^ uint32_t(j) * 19349663u ^ seed * 83492791u;
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    return float(h & 0xffffu) / 65535.0f;
  };
  const float x = u * float(fu), y = v * float(fv);
  const int i = int(std::floor(x)), j = int(std::floor(y));
  const float tx = x - float(i), ty = y - float(j);
  const float sx = tx * tx * (3 - 2 * tx), sy = ty * ty * (3 - 2 * ty);
  const float a = hash(i, j) + (hash(i + 1, j) - hash(i, j)) * sx;
  const float b = hash(i, j + 1) + (hash(i + 1, j + 1) - hash(i, j + 1)) * sx;
  return a + (b - a) * sy;
}

}  // namespace

Image8 shadeMap(const Image8& albedo, const TriangleMesh& mesh, const ShLight& light) {
  Image8 out = albedo;
  const int w = albedo.width, h = albedo.height;
  if (albedo.empty()) return out;
  std::vector<uint8_t> done(size_t(w) * size_t(h), 0);
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const Vertex* v[3] = {&mesh.vertices[mesh.indices[t]], &mesh.vertices[mesh.indices[t + 1]],
                          &mesh.vertices[mesh.indices[t + 2]]};
    const glm::vec2 a = v[0]->uv * glm::vec2(w, h), b = v[1]->uv * glm::vec2(w, h), c = v[2]->uv * glm::vec2(w, h);
    const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (std::abs(area) < 1e-9f) continue;
    const int x0 = int(std::floor(std::min({a.x, b.x, c.x}))), x1 = int(std::ceil(std::max({a.x, b.x, c.x})));
    const int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y})))),
              y1 = std::min(h - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
    for (int y = y0; y <= y1; ++y)
      for (int xs = x0; xs <= x1; ++xs) {
        const glm::vec2 p(float(xs) + 0.5f, float(y) + 0.5f);
        const float w1 = ((p.x - a.x) * (c.y - a.y) - (p.y - a.y) * (c.x - a.x)) / area;
        const float w2 = ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / area;
        const float w0 = 1.0f - w1 - w2;
        if (w0 < -1e-4f || w1 < -1e-4f || w2 < -1e-4f) continue;
        const int x = ((xs % w) + w) % w;
        const size_t i = size_t(y) * size_t(w) + size_t(x);
        if (done[i]) continue;
        done[i] = 1;
        glm::vec3 n = w0 * v[0]->normal + w1 * v[1]->normal + w2 * v[2]->normal;
        if (glm::length(n) < 1e-8f) continue;
        const glm::vec3 e = glm::max(shIrradiance(light, glm::normalize(n)), glm::vec3(0.0f));
        uint8_t* px = out.at(x, y);
        for (int k = 0; k < 3; ++k) px[k] = encodeMapValue(decodeMapValue(px[k]) * e[k]);
      }
  }
  return out;
}

namespace {

// The map's texels on the surface's raster (at most kRasterSide a side).
struct MapRaster {
  CylinderRaster raster;
  int rs = 0, w = 0, h = 0;
  size_t texel(int x, int y) const {
    return size_t(std::min(rs - 1, y * rs / h)) * size_t(rs) + size_t(std::min(rs - 1, x * rs / w));
  }
};

// Which seen texels lend their detail (1 in the mask), and the median of a
// sample of them (linear), the fill's prior where none is given.
std::optional<glm::vec3> detailSources(const Image8& map, const TriangleMesh& surface, const MapRaster& r,
                                       const FinishOptions& options, std::vector<uint8_t>& source) {
  const int w = map.width, h = map.height;
  source.assign(size_t(w) * size_t(h), 0);
  std::vector<float> channel[3];
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const uint8_t* p = map.at(x, y);
      if (p[3] != 255) continue;
      bool lends = true;
      if (options.transparentNear && options.prior) {  // hair: only what is nearer the hair's colour than the skin's
        const glm::vec3 lin(decodeMapValue(p[0]), decodeMapValue(p[1]), decodeMapValue(p[2]));
        lends = glm::length(lin - *options.prior) < 0.8f * glm::length(lin - *options.transparentNear);
      }
      if (options.regions) {
        const int64_t v = r.raster.nearestVertex(surface, r.texel(x, y));
        lends = v >= 0 && size_t(v) < options.regions->size() && lendsDetail((*options.regions)[size_t(v)]);
      }
      if (!lends) continue;
      source[size_t(y) * size_t(w) + size_t(x)] = 1;
      if ((x + y) % 7 == 0)  // a sample is enough for the median
        for (int c = 0; c < 3; ++c) channel[c].push_back(decodeMapValue(p[c]));
    }
  if (options.prior) return options.prior;
  if (channel[0].empty()) return std::nullopt;
  glm::vec3 median;
  for (int c = 0; c < 3; ++c) {
    std::nth_element(channel[c].begin(), channel[c].begin() + std::ptrdiff_t(channel[c].size() / 2), channel[c].end());
    median[c] = channel[c][channel[c].size() / 2];
  }
  return median;
}

// The completed albedo shaded by the light at each raster texel's normal (1
// where no surface), interpolated at full size; the bake's confidence as grey;
// alpha 255 where seen well, else 0.
void shadeAndCover(FinishedMap& out, const Image8& map, const TriangleMesh& surface, const MapRaster& r,
                   const ShLight& light) {
  const int w = map.width, h = map.height, rs = r.rs;
  std::vector<glm::vec3> irradiance(size_t(rs) * size_t(rs), glm::vec3(1.0f));
  for (size_t i = 0; i < irradiance.size(); ++i) {
    const glm::vec3 n = r.raster.normal(surface, i);
    if (glm::length(n) > 0.0f) irradiance[i] = glm::max(shIrradiance(light, n), glm::vec3(0.0f));
  }
  out.shaded = Image8(w, h);
  out.coverage = Image8(w, h);
  for (int y = 0; y < h; ++y) {
    const float fy = std::clamp((float(y) + 0.5f) * float(rs) / float(h) - 0.5f, 0.0f, float(rs - 1));
    const int y0 = int(fy), y1 = std::min(y0 + 1, rs - 1);
    const float ty = fy - float(y0);
    for (int x = 0; x < w; ++x) {
      const float fx = std::clamp((float(x) + 0.5f) * float(rs) / float(w) - 0.5f, 0.0f, float(rs - 1));
      const int x0 = int(fx), x1 = std::min(x0 + 1, rs - 1);
      const float tx = fx - float(x0);
      auto at = [&](int xx, int yy) { return irradiance[size_t(yy) * size_t(rs) + size_t(xx)]; };
      const glm::vec3 e =
          (at(x0, y0) * (1 - tx) + at(x1, y0) * tx) * (1 - ty) + (at(x0, y1) * (1 - tx) + at(x1, y1) * tx) * ty;
      uint8_t* a = out.albedo.at(x, y);
      uint8_t* s = out.shaded.at(x, y);
      uint8_t* c = out.coverage.at(x, y);
      for (int k = 0; k < 3; ++k) {
        s[k] = encodeMapValue(decodeMapValue(a[k]) * e[k]);
        c[k] = map.at(x, y)[3];
      }
      c[3] = 255;
      a[3] = s[3] = a[3] == 255 ? 255 : 0;  // alpha: seen (specks not), as the thesis's maps
    }
  }
}

// Hair: alpha = opacity. Seen texels by how much nearer the hair's colour
// than the skin's they are; unseen ones whole; thinning out in strands
// (noise fine across, long along the hair) towards the shell's edge.
void hairOpacity(FinishedMap& out, const Image8& map, const TriangleMesh& surface, const MapRaster& r,
                 const FinishOptions& options, const glm::vec3& hairColour) {
  const int w = map.width, h = map.height;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t t = r.texel(x, y);
      float alpha = 0.0f;
      if (r.raster.triangle[t] >= 0) {
        const float e = r.raster.interpolate(surface, *options.edge, t);
        const float c = float(map.at(x, y)[3]) / 255.0f;
        float hairness = 1.0f;
        // (Only near the hairline, where a fringe or a parting meets the skin:
        // over the crown a colour like the skin's is still hair, seen edge-on.)
        if (options.transparentNear && c > 0.0f && e < 1.0f) {
          const uint8_t* a = out.albedo.at(x, y);
          const glm::vec3 lin(decodeMapValue(a[0]), decodeMapValue(a[1]), decodeMapValue(a[2]));
          const float toHair = glm::length(lin - hairColour), toSkin = glm::length(lin - *options.transparentNear);
          const float share = toSkin / std::max(toSkin + toHair, 1e-6f);
          hairness = 1.0f - (1.0f - std::clamp((share - 0.3f) / 0.25f, 0.0f, 1.0f)) * (1.0f - e);
        }
        const float u = (float(x) + 0.5f) / float(w), v = (float(y) + 0.5f) / float(h);
        const float strands = 0.65f * valueNoise(u, v, 240, 5, 11u) + 0.35f * valueNoise(u, v, 600, 12, 23u);
        const float thin = std::clamp((e - 0.75f * strands) / 0.25f, 0.0f, 1.0f);
        alpha = (c * hairness + (1.0f - c)) * thin;
      }
      out.albedo.at(x, y)[3] = out.shaded.at(x, y)[3] = uint8_t(std::lround(alpha * 255.0f));
    }
}

}  // namespace

FinishedMap finishMap(const BakeResult& baked, const TriangleMesh& surface, const CylinderProjection& cylinder,
                      const ShLight& light, const FinishOptions& options) {
  const Image8& map = baked.map;
  MapRaster r;
  r.w = map.width, r.h = map.height;
  r.rs = std::min(kRasterSide, std::max(r.w, r.h));
  r.raster = rasterizeOnCylinder(surface, cylinder, r.rs);
  std::vector<uint8_t> source;
  CompletionOptions completion;
  completion.prior = detailSources(map, surface, r, options, source);
  completion.vertical = options.vertical;
  completion.mirror = options.mirror;
  completion.detail = options.detail;
  completion.detailScale = options.detailScale;
  completion.seed = options.seed;
  if (options.cover && options.coverEdge && options.coverColour)
    completion.cover = coverOf(*options.cover, *options.coverEdge, cylinder, *options.coverColour);
  FinishedMap out;
  out.albedo = completeMap(map, source, completion, &out.stats);
  shadeAndCover(out, map, surface, r, light);
  if (options.edge && options.edge->size() == surface.vertices.size())
    hairOpacity(out, map, surface, r, options, completion.prior.value_or(glm::vec3(0.1f)));
  return out;
}

}  // namespace facestyler
