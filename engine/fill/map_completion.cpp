#include "fill/map_completion.h"

#include "core/error.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <thread>

namespace facestyler {
namespace {

constexpr float kSure = 254.5f / 255.0f;  // alpha 255 in the 8-bit map
constexpr float kMirrorMidline = 0.01f;   // the mirror fades in from this far (of the width) from the midline
// A grazing texel by a large gap's boundary strays from the fill's mirror
// image when their local means differ by this share of the fill's level
// (linear light): from the first it keeps less of its photographs, from the
// second none.
constexpr float kStrayFrom = 0.12f, kStrayTo = 0.3f;

float smoothstep(float a, float b, float x) {
  const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// `v` (w x h, row-major) at (fx, fy) in its texels (centres at whole
// numbers), bilinear, wrapping in x (the map's left and right edges meet) and
// clamping in y.
template <typename T>
T bilinearWrapped(const std::vector<T>& v, int w, int h, float fx, float fy) {
  fy = std::clamp(fy, 0.0f, float(h - 1));
  const int y0 = int(fy), y1 = std::min(y0 + 1, h - 1);
  const float ty = fy - float(y0);
  if (fx < 0.0f) fx += float(w);
  const int x0 = int(fx) % w, x1 = (x0 + 1) % w;
  const float tx = fx - std::floor(fx);
  auto at = [&](int xx, int yy) { return v[size_t(yy) * size_t(w) + size_t(xx)]; };
  return (at(x0, y0) * (1 - tx) + at(x1, y0) * tx) * (1 - ty) + (at(x0, y1) * (1 - tx) + at(x1, y1) * tx) * ty;
}

// A Gaussian blur that wraps around in x (the map's left and right edges meet) and clamps in y.
cv::Mat blurWrapped(const cv::Mat& m, double sigma) {
  if (sigma <= 0.0) return m.clone();
  const int pad = std::min(m.cols, int(std::ceil(3.0 * sigma)) + 1);
  cv::Mat padded;
  cv::copyMakeBorder(m, padded, 0, 0, pad, pad, cv::BORDER_WRAP);
  cv::GaussianBlur(padded, padded, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
  return padded(cv::Rect(pad, 0, m.cols, m.rows)).clone();
}

// One level of the membrane: values (3 a texel) and which are fixed.
struct Level {
  int w = 0, h = 0;
  std::vector<float> v;
  std::vector<uint8_t> known;
};

Level restrictLevel(const Level& fine) {
  Level c;
  c.w = (fine.w + 1) / 2;
  c.h = (fine.h + 1) / 2;
  c.v.assign(size_t(c.w) * size_t(c.h) * 3, 0.0f);
  c.known.assign(size_t(c.w) * size_t(c.h), 0);
  for (int y = 0; y < c.h; ++y)
    for (int x = 0; x < c.w; ++x) {
      float sum[3] = {0, 0, 0};
      int n = 0;
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const int fx = 2 * x + dx, fy = 2 * y + dy;
          if (fx >= fine.w || fy >= fine.h) continue;
          const size_t i = size_t(fy) * size_t(fine.w) + size_t(fx);
          if (!fine.known[i]) continue;
          for (int k = 0; k < 3; ++k) sum[k] += fine.v[3 * i + size_t(k)];
          ++n;
        }
      const size_t i = size_t(y) * size_t(c.w) + size_t(x);
      if (n > 0) {
        c.known[i] = 1;
        for (int k = 0; k < 3; ++k) c.v[3 * i + size_t(k)] = sum[k] / float(n);
      }
    }
  return c;
}

// The unknown texels of `fine` from `coarse`, bilinear (wrapping in x).
void prolong(const Level& coarse, Level& fine) {
  for (int y = 0; y < fine.h; ++y) {
    const float cy = std::clamp((float(y) + 0.5f) * 0.5f - 0.5f, 0.0f, float(coarse.h - 1));
    const int y0 = int(cy), y1 = std::min(y0 + 1, coarse.h - 1);
    const float fy = cy - float(y0);
    for (int x = 0; x < fine.w; ++x) {
      const size_t i = size_t(y) * size_t(fine.w) + size_t(x);
      if (fine.known[i]) continue;
      float cx = (float(x) + 0.5f) * 0.5f - 0.5f;
      if (cx < 0.0f) cx += float(coarse.w);
      const int x0 = int(cx) % coarse.w, x1 = (x0 + 1) % coarse.w;
      const float fx = cx - std::floor(cx);
      for (int k = 0; k < 3; ++k) {
        auto at = [&](int xx, int yy) {
          return coarse.v[3 * (size_t(yy) * size_t(coarse.w) + size_t(xx)) + size_t(k)];
        };
        const float top = at(x0, y0) * (1 - fx) + at(x1, y0) * fx;
        const float bottom = at(x0, y1) * (1 - fx) + at(x1, y1) * fx;
        fine.v[3 * i + size_t(k)] = top * (1 - fy) + bottom * fy;
      }
    }
  }
}

// One texel's update of the screened Laplace equation (sum of neighbours -
// (n + lambda) v = 0), over-relaxed; periodic in x, Neumann in y.
inline void relaxTexel(Level& g, int x, int y, float lambda) {
  constexpr float omega = 1.6f;
  const size_t row = size_t(y) * size_t(g.w), i = row + size_t(x);
  const size_t l = row + size_t(x > 0 ? x - 1 : g.w - 1), r = row + size_t(x + 1 < g.w ? x + 1 : 0);
  float n = 2.0f;
  float s0 = g.v[3 * l] + g.v[3 * r], s1 = g.v[3 * l + 1] + g.v[3 * r + 1], s2 = g.v[3 * l + 2] + g.v[3 * r + 2];
  if (y > 0) {
    const size_t u = i - size_t(g.w);
    s0 += g.v[3 * u], s1 += g.v[3 * u + 1], s2 += g.v[3 * u + 2], n += 1.0f;
  }
  if (y + 1 < g.h) {
    const size_t d = i + size_t(g.w);
    s0 += g.v[3 * d], s1 += g.v[3 * d + 1], s2 += g.v[3 * d + 2], n += 1.0f;
  }
  const float inv = 1.0f / (n + lambda);
  float* p = &g.v[3 * i];
  p[0] += omega * (s0 * inv - p[0]);
  p[1] += omega * (s1 * inv - p[1]);
  p[2] += omega * (s2 * inv - p[2]);
}

// Red-black successive over-relaxation at the unknown texels. A red texel's
// neighbours are all black, so both halves of the rows of one colour run in
// parallel.
void relax(Level& g, float lambda, int iterations) {
  auto sweep = [&](int colour, int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const uint8_t* known = g.known.data() + size_t(y) * size_t(g.w);
      for (int x = (y + colour) & 1; x < g.w; x += 2)
        if (!known[x]) relaxTexel(g, x, y, lambda);
    }
  };
  const bool parallel = size_t(g.w) * size_t(g.h) >= 256 * 256;
  for (int it = 0; it < iterations; ++it)
    for (int colour = 0; colour < 2; ++colour) {
      if (!parallel) {
        sweep(colour, 0, g.h);
        continue;
      }
      std::thread half([&] { sweep(colour, 0, g.h / 2); });
      sweep(colour, g.h / 2, g.h);
      half.join();
    }
}

// The same over a list of texels (x, y) of each colour.
void relaxListed(Level& g, float lambda, int iterations,
                 const std::array<std::vector<std::pair<uint16_t, uint16_t>>, 2>& texels) {
  for (int it = 0; it < iterations; ++it)
    for (const auto& list : texels) {
      const size_t half = list.size() / 2;
      auto run = [&](size_t a, size_t b) {
        for (size_t k = a; k < b; ++k) relaxTexel(g, list[k].first, list[k].second, lambda);
      };
      if (list.size() < 20000) {
        run(0, list.size());
        continue;
      }
      std::thread other([&] { run(0, half); });
      run(half, list.size());
      other.join();
    }
}

// The membrane: `top` (its known texels fixed) solved from coarse to fine.
// The finest level is relaxed only within `band` texels of a known one:
// further out the solution is smooth, and the next level's, interpolated, stays.
void solveMembrane(Level& top, float lambda, int band) {
  std::vector<Level> levels;
  levels.push_back(std::move(top));
  while (std::min(levels.back().w, levels.back().h) > 8) levels.push_back(restrictLevel(levels.back()));
  const size_t last = levels.size() - 1;
  relax(levels[last], lambda * std::pow(4.0f, float(last)), 400);
  for (size_t l = last; l-- > 0;) {
    prolong(levels[l + 1], levels[l]);
    const int iterations = std::min(60, int(8.0 * std::pow(1.6, double(l))));
    const float screened = lambda * std::pow(4.0f, float(l));
    if (l > 0) {
      relax(levels[l], screened, iterations);
      continue;
    }
    Level& fine = levels[0];
    cv::Mat known(fine.h, fine.w, CV_8U, fine.known.data());
    cv::Mat near;
    cv::dilate(known, near, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * band + 1, 2 * band + 1)));
    std::array<std::vector<std::pair<uint16_t, uint16_t>>, 2> active;
    for (int y = 0; y < fine.h; ++y) {
      const uint8_t *k = near.ptr<uint8_t>(y), *f = fine.known.data() + size_t(y) * size_t(fine.w);
      for (int x = 0; x < fine.w; ++x)
        if (k[x] && !f[x]) active[size_t((x + y) & 1)].push_back({uint16_t(x), uint16_t(y)});
    }
    relaxListed(fine, screened, iterations, active);
  }
  top = std::move(levels.front());
}

// The map at the fill's resolution: linear colour (confidence-weighted means
// of the texels it stands for), confidence, and which texels lend detail.
struct Work {
  int width = 0, height = 0;
  std::vector<glm::vec3> colour;
  std::vector<float> confidence;
  std::vector<uint8_t> detailSource;  // empty: none
  float detail = 1.0f;
  float detailScale = 0.0f;
};

// The high-pass of the seen texels `source` marks (each colour less the blur
// of the seen colours around it), within their bounding box; and where whole
// patches of it lie (top-left corners). Empty when there is none.
struct DetailSource {
  cv::Mat high;  // CV_32FC3
  std::vector<cv::Point> patches;
};

DetailSource detailSource(const Work& in, const cv::Mat& seen, int ps) {
  const int w = in.width, h = in.height;
  DetailSource out;
  if (in.detailSource.empty() || in.detail <= 0.0f) return out;
  const double sigma = in.detailScale > 0.0f ? double(in.detailScale) : std::max(1.5, double(w) / 512.0);
  const int reach = int(std::ceil(3.0 * sigma));
  cv::Mat src(h, w, CV_8U);
  for (size_t i = 0; i < size_t(w) * size_t(h); ++i) src.data[i] = uint8_t(seen.data[i] && in.detailSource[i]);
  const cv::Rect box = cv::boundingRect(src);
  if (box.width < ps || box.height < ps) return out;
  const cv::Rect area = (box + cv::Size(2 * reach, 2 * reach) - cv::Point(reach, reach)) & cv::Rect(0, 0, w, h);
  cv::Mat colour(area.height, area.width, CV_32FC3), weight(area.height, area.width, CV_32F);
  for (int y = 0; y < area.height; ++y) {
    cv::Vec3f* c = colour.ptr<cv::Vec3f>(y);
    float* wt = weight.ptr<float>(y);
    const uint8_t* s = seen.ptr<uint8_t>(area.y + y) + area.x;
    const glm::vec3* from = in.colour.data() + size_t(area.y + y) * size_t(w) + size_t(area.x);
    for (int x = 0; x < area.width; ++x) {
      wt[x] = s[x] ? 1.0f : 0.0f;
      c[x] = s[x] ? cv::Vec3f(from[x].r, from[x].g, from[x].b) : cv::Vec3f(0, 0, 0);
    }
  }
  cv::Mat num, den;
  cv::GaussianBlur(colour, num, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
  cv::GaussianBlur(weight, den, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
  out.high = cv::Mat(area.height, area.width, CV_32FC3);
  for (int y = 0; y < area.height; ++y) {
    const cv::Vec3f *c = colour.ptr<cv::Vec3f>(y), *nu = num.ptr<cv::Vec3f>(y);
    const float* de = den.ptr<float>(y);
    cv::Vec3f* hi = out.high.ptr<cv::Vec3f>(y);
    for (int x = 0; x < area.width; ++x) hi[x] = c[x] - nu[x] / std::max(de[x], 1e-6f);
  }
  // Patches of sources only, away from the sources' edges (the blur reaches 3 sigma).
  cv::Mat inner;
  cv::erode(src(area), inner, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * reach + 1, 2 * reach + 1)));
  cv::Mat integral;
  cv::integral(inner, integral, CV_32S);
  const int stride = std::max(1, ps / 4);
  for (int y = 0; y + ps <= area.height; y += stride)
    for (int x = 0; x + ps <= area.width; x += stride) {
      const int sum = integral.at<int>(y + ps, x + ps) - integral.at<int>(y, x + ps) - integral.at<int>(y + ps, x) +
                      integral.at<int>(y, x);
      if (sum == ps * ps) out.patches.push_back({x, y});
    }
  return out;
}

// A periodic tile of detail `side` texels square: patches of the source laid
// at every half patch with overlapping windows, normalised so the variance
// stays the source's.
cv::Mat detailTile(const DetailSource& source, int side, int ps, bool vertical, uint32_t seed) {
  std::vector<float> window(static_cast<size_t>(ps), 0.0f);
  for (int i = 0; i < ps; ++i) window[size_t(i)] = float(std::pow(std::sin(std::numbers::pi * (i + 0.5) / ps), 2.0));
  cv::Mat tile(side, side, CV_32FC3, cv::Scalar::all(0)), weight2(side, side, CV_32F, cv::Scalar(0));
  std::mt19937 rng(seed);
  std::uniform_int_distribution<size_t> pick(0, source.patches.size() - 1);
  const int step = std::max(1, ps / 2);
  for (int y0 = 0; y0 < side; y0 += step)
    for (int x0 = 0; x0 < side; x0 += step) {
      const cv::Point s = source.patches[pick(rng)];
      const bool flip = !vertical && (rng() & 1u);
      for (int j = 0; j < ps; ++j) {
        const int y = (y0 + j) % side;
        const cv::Vec3f* from = source.high.ptr<cv::Vec3f>(s.y + j) + s.x;
        cv::Vec3f* to = tile.ptr<cv::Vec3f>(y);
        float* to2 = weight2.ptr<float>(y);
        for (int i = 0; i < ps; ++i) {
          const int x = (x0 + i) % side;
          const float wt = window[size_t(i)] * window[size_t(j)];
          to[x] += wt * from[flip ? ps - 1 - i : i];
          to2[x] += wt * wt;
        }
      }
    }
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) tile.at<cv::Vec3f>(y, x) /= std::sqrt(std::max(weight2.at<float>(y, x), 1e-8f));
  return tile;
}

// How much each texel's mirror image (column w - 1 - x) was seen well,
// smoothed over about a third of a patch; worked out at a quarter of the size.
cv::Mat mirrorWeights(const Work& in, int ps) {
  const int w = in.width, h = in.height;
  const int qw = std::max(1, w / 4), qh = std::max(1, h / 4);
  cv::Mat quarter(qh, qw, CV_32F);
  for (int y = 0; y < qh; ++y)
    for (int x = 0; x < qw; ++x) {
      const int fy = std::min(h - 1, y * h / qh + h / qh / 2), fx = std::min(w - 1, x * w / qw + w / qw / 2);
      quarter.at<float>(y, x) = smoothstep(0.6f, 0.98f, in.confidence[size_t(fy) * size_t(w) + size_t(w - 1 - fx)]);
    }
  // Wide enough that the guide's change from the mirror to the prior is no
  // step of its own (the membrane only keeps the fill to the seen texels).
  quarter = blurWrapped(quarter, std::max(1.0, double(ps) / 3.0));
  cv::Mat full;
  cv::resize(quarter, full, cv::Size(w, h), 0, 0, cv::INTER_LINEAR);
  return full;
}

// Near the boundary of a large gap: each unseen texel p within `reach` of a
// seen one, the seen colour at its mirror image across the boundary (about
// the edge beyond p's nearest seen texel q: the texel next to p takes q, the
// one after it q's inner neighbour, and so on), and the weight the fill takes
// it at (1 out to a third of `reach`, easing to 0 at `reach`; 0 where the
// image is not seen). A seen side that darkens or lightens up to the boundary
// (a jaw's shadow line, a hairline, a cap's rim) then goes on as its own
// mirror image for a few texels before the fill proper: the colours either
// side of the boundary agree over a band, not only at the last texel, and
// the filled side carries the photograph's own texture there.
struct Reflection {
  std::vector<uint32_t> image;  // the seen texel each takes (valid where weight > 0)
  std::vector<float> weight;    // empty: none
};

Reflection reflectionAcross(const Work& in, const cv::Mat& seen, float reach) {
  const int w = in.width, h = in.height;
  Reflection out;
  if (reach < 1.0f || cv::countNonZero(seen) == 0) return out;
  const cv::Mat unseen = seen == 0;
  cv::Mat dist;
  cv::distanceTransform(unseen, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const size_t n = size_t(w) * size_t(h);
  // Only the large gaps (a 200th of the map or more: the sides, the back, under
  // the chin): a small one (a nostril, the mouth's slit, behind an eyeball)
  // would take its rim reflected from all round, a ragged ring.
  cv::Mat gaps, gapStats, centroids;
  const int gapCount = cv::connectedComponentsWithStats(unseen, gaps, gapStats, centroids, 4, CV_32S);
  out.image.resize(n);
  out.weight.assign(n, 0.0f);
  bool any = false;
  for (int y = 1; y + 1 < h; ++y) {
    const float *row = dist.ptr<float>(y), *up = dist.ptr<float>(y - 1), *down = dist.ptr<float>(y + 1);
    const int* gap = gaps.ptr<int>(y);
    for (int x = 1; x + 1 < w; ++x) {
      const float d = row[x];
      if (d <= 0.0f || d >= reach) continue;
      if (gap[x] <= 0 || gap[x] >= gapCount || double(gapStats.at<int>(gap[x], cv::CC_STAT_AREA)) * 200.0 < double(n))
        continue;
      // The distance grows away from the nearest seen texel q, so its gradient
      // points from q to here; q = p - d g.
      glm::vec2 g(row[x + 1] - row[x - 1], down[x] - up[x]);
      const float len = glm::length(g);
      if (len < 1e-3f) continue;  // on a ridge between two boundaries: no one image
      g /= len;
      const glm::vec2 image = glm::vec2(float(x), float(y)) - (2.0f * d - 1.0f) * g;
      const int rx = int(std::lround(image.x)), ry = int(std::lround(image.y));
      if (rx < 0 || ry < 0 || rx >= w || ry >= h || !seen.at<uint8_t>(ry, rx)) continue;
      const size_t i = size_t(y) * size_t(w) + size_t(x);
      out.image[i] = uint32_t(ry) * uint32_t(w) + uint32_t(rx);
      out.weight[i] = 1.0f - smoothstep(reach / 3.0f, reach, d);
      any = true;
    }
  }
  if (!any) return {};
  return out;
}

// The cover's weight at each texel of a w x h work (empty: no cover).
std::vector<float> coverAt(const CompletionCover& cover, int w, int h) {
  const int s = cover.size;
  if (s <= 0 || cover.weight.size() != size_t(s) * size_t(s)) return {};
  std::vector<float> out(size_t(w) * size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float v = bilinearWrapped(cover.weight, s, s, (float(x) + 0.5f) * float(s) / float(w) - 0.5f,
                                      (float(y) + 0.5f) * float(s) / float(h) - 0.5f);
      out[size_t(y) * size_t(w) + size_t(x)] = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
    }
  return out;
}

// The encoding's inverse, tabulated.
const std::array<float, 256>& decodeTable() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) t[size_t(i)] = float(i) * float(i) / (255.0f * 255.0f);
    return t;
  }();
  return table;
}

Work downsample(const Image8& map, std::span<const uint8_t> source, int factor) {
  Work wk;
  wk.width = (map.width + factor - 1) / factor;
  wk.height = (map.height + factor - 1) / factor;
  const size_t n = size_t(wk.width) * size_t(wk.height);
  wk.colour.assign(n, glm::vec3(0.0f));
  wk.confidence.assign(n, 0.0f);
  if (!source.empty()) wk.detailSource.assign(n, 1);
  std::vector<float> weight(n, 0.0f), count(n, 0.0f);
  const auto& decode = decodeTable();
  for (int y = 0; y < map.height; ++y) {
    const size_t row = size_t(y / factor) * size_t(wk.width);
    for (int x = 0; x < map.width; ++x) {
      const uint8_t* p = map.at(x, y);
      const size_t i = row + size_t(x / factor);
      const float c = float(p[3]) / 255.0f;
      wk.colour[i] += glm::vec3(decode[p[0]], decode[p[1]], decode[p[2]]) * std::max(c, 1e-3f);
      weight[i] += std::max(c, 1e-3f);
      wk.confidence[i] += c;
      count[i] += 1.0f;
      if (!source.empty() && !(source[size_t(y) * size_t(map.width) + size_t(x)] && p[3] == 255))
        wk.detailSource[i] = 0;
    }
  }
  for (size_t i = 0; i < n; ++i) {
    wk.colour[i] /= weight[i];
    wk.confidence[i] /= count[i];
  }
  return wk;
}

// Fill::distrust, from the fill and its reflection: the local means worked
// out at a quarter of the size (they are smooth) and interpolated.
std::vector<float> distrustOf(const Work& in, const std::vector<glm::vec3>& fill, const Reflection& reflection) {
  const int w = in.width, h = in.height;
  if (reflection.weight.empty()) return {};
  const int qw = std::max(1, (w + 3) / 4), qh = std::max(1, (h + 3) / 4);
  cv::Mat diff(qh, qw, CV_32FC3, cv::Scalar::all(0)), weight(qh, qw, CV_32F, cv::Scalar(0)),
      level(qh, qw, CV_32F, cv::Scalar(0));
  std::vector<uint32_t> grazing;  // texels that take a distrust
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * size_t(w) + size_t(x);
      if (!(reflection.weight[i] > 0.0f && in.confidence[i] > 0.0f && in.confidence[i] < kSure)) continue;
      grazing.push_back(uint32_t(i));
      const glm::vec3 d = in.colour[i] - fill[i];
      diff.at<cv::Vec3f>(y / 4, x / 4) += cv::Vec3f(d.r, d.g, d.b);
      weight.at<float>(y / 4, x / 4) += 1.0f;
      level.at<float>(y / 4, x / 4) += glm::length(fill[i]);
    }
  if (grazing.empty()) return {};
  const double sigma = std::max(0.25, double(w) / 512.0);  // about 8 texels of a 1024 map, in quarter texels
  const cv::Mat mean = blurWrapped(diff, sigma), norm = blurWrapped(weight, sigma),
                meanLevel = blurWrapped(level, sigma);
  std::vector<float> out(size_t(w) * size_t(h), 0.0f);
  for (const uint32_t i : grazing) {
    const int x = int(i % uint32_t(w)), y = int(i / uint32_t(w));
    // Bilinear at the texel's place in the quarter-size lattice.
    const float fx = std::clamp((float(x) + 0.5f) / 4.0f - 0.5f, 0.0f, float(qw - 1));
    const float fy = std::clamp((float(y) + 0.5f) / 4.0f - 0.5f, 0.0f, float(qh - 1));
    const int x0 = int(fx), y0 = int(fy), x1 = std::min(x0 + 1, qw - 1), y1 = std::min(y0 + 1, qh - 1);
    const float tx = fx - float(x0), ty = fy - float(y0);
    auto lerp2 = [&]<typename T>(const cv::Mat& m, T) {
      return (m.at<T>(y0, x0) * (1 - tx) + m.at<T>(y0, x1) * tx) * (1 - ty) +
             (m.at<T>(y1, x0) * (1 - tx) + m.at<T>(y1, x1) * tx) * ty;
    };
    const float k = lerp2(norm, float{});
    if (k <= 1e-6f) continue;
    const cv::Vec3f d = lerp2(mean, cv::Vec3f{}) / k;
    const float stray = float(cv::norm(d)) / std::max(lerp2(meanLevel, float{}) / k, 0.05f);
    out[i] = reflection.weight[i] * smoothstep(kStrayFrom, kStrayTo, stray);
  }
  return out;
}

// The fill at the work's resolution: guide + membrane + reflection, every
// texel; and how far its grazing texels' photographs are to be trusted.
struct Fill {
  std::vector<glm::vec3> colour;
  // By a large gap's boundary, how much less of its photographs a grazing
  // texel keeps (0-1; empty: none): its photographs' colours, averaged over
  // a few texels (the skin's grain averages out, a shadow line or the
  // background beyond the face does not), against the fill's mirror image.
  std::vector<float> distrust;
};

Fill fillOf(const Work& in, const CompletionOptions& options, CompletionStats& stats) {
  const int w = in.width, h = in.height;
  const size_t n = size_t(w) * size_t(h);
  // Seen: sure texels, less specks of one or two (a stray texel is no boundary to trust).
  cv::Mat seen(h, w, CV_8U);
  for (size_t i = 0; i < n; ++i) seen.data[i] = in.confidence[i] >= kSure ? 1 : 0;
  cv::morphologyEx(seen, seen, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  const size_t seenCount = size_t(cv::countNonZero(seen));
  stats.seen = double(seenCount) / double(n);

  // The prior: given, else the mean of what was seen at all, else grey.
  glm::vec3 prior = options.prior.value_or(glm::vec3(0.25f));
  if (!options.prior) {
    glm::dvec3 sum(0.0);
    double weight = 0.0;
    for (size_t i = 0; i < n; ++i) {
      sum += double(in.confidence[i]) * glm::dvec3(in.colour[i]);
      weight += double(in.confidence[i]);
    }
    if (weight > 0.0) prior = glm::vec3(sum / weight);
  }

  // 1. The guide: the mirror where it was seen well, else the prior plus detail
  // (two periodic tiles of unrelated sizes, so the sum does not repeat within the map).
  const int ps = std::clamp(w / 64, 8, 64);
  const DetailSource source = detailSource(in, seen, ps);
  cv::Mat tileA, tileB;
  if (!source.patches.empty()) {
    const int side = std::clamp(w / 8, 4 * ps, 512);
    tileA = detailTile(source, side, ps, options.vertical, options.seed);
    tileB = detailTile(source, side + side / 4 + 1, ps, options.vertical, options.seed * 7919u + 1u);
  }
  const float detailScale = options.detail * float(std::sqrt(0.5));
  const cv::Mat mirror = options.mirror ? mirrorWeights(in, ps) : cv::Mat();
  const std::vector<float> cover = coverAt(options.cover, w, h);
  const Reflection reflection = reflectionAcross(in, seen, options.reflect * float(w));
  // Within a few hundredths of the width of the midline a texel's mirror lies
  // beside it: it brings nothing the membrane does not, only its own edges
  // (the chin's contour) reflected, so the mirror fades out there.
  const float mid = 0.5f * float(w - 1), fadeFrom = kMirrorMidline * float(w);
  auto midlineFade = [&](int x) { return smoothstep(fadeFrom, 2.5f * fadeFrom, std::abs(float(x) - mid)); };
  Level membrane;  // the membrane of (seen - guide)
  membrane.w = w;
  membrane.h = h;
  membrane.v.assign(n * 3, 0.0f);
  membrane.known.assign(n, 0);
  std::vector<glm::vec3> fill(n);
  size_t mirrored = 0, detailed = 0;
  for (int y = 0; y < h; ++y) {
    const size_t row = size_t(y) * size_t(w);
    const float* m = mirror.empty() ? nullptr : mirror.ptr<float>(y);
    const cv::Vec3f* a = tileA.empty() ? nullptr : tileA.ptr<cv::Vec3f>(y % tileA.rows);
    const cv::Vec3f* b = tileB.empty() ? nullptr : tileB.ptr<cv::Vec3f>(y % tileB.rows);
    const uint8_t* isSeen = seen.ptr<uint8_t>(y);
    for (int x = 0, xa = 0, xb = 0; x < w; ++x) {
      const size_t i = row + size_t(x);
      const float cw = cover.empty() ? 0.0f : cover[i];
      glm::vec3 g = glm::mix(prior, options.cover.colour, cw);
      if (a) {
        const cv::Vec3f d = (a[xa] + b[xb]) * (detailScale * (1.0f - cw));
        g += glm::vec3(d[0], d[1], d[2]);
        detailed += !isSeen[x];
        if (++xa == tileA.cols) xa = 0;
        if (++xb == tileB.cols) xb = 0;
      }
      const float mw = m ? m[x] * midlineFade(x) : 0.0f;
      if (mw > 0.001f) g = glm::mix(g, in.colour[row + size_t(w - 1 - x)], mw);
      mirrored += !isSeen[x] && mw > 0.5f;
      fill[i] = g;
      if (isSeen[x]) {
        membrane.known[i] = 1;
        const glm::vec3 d = in.colour[i] - g;
        membrane.v[3 * i] = d.r;
        membrane.v[3 * i + 1] = d.g;
        membrane.v[3 * i + 2] = d.b;
      }
    }
  }
  stats.mirrored = double(mirrored) / double(n);
  stats.detailed = double(detailed) / double(n);

  // 2. The membrane, screened towards 0 over `reach` of the width.
  const float reachTexels = std::max(1.0f, options.reach * float(w));
  const float lambda = options.prior ? 1.0f / (reachTexels * reachTexels) : 0.0f;
  if (seenCount > 0) solveMembrane(membrane, lambda, std::max(8, w / 128));
  for (size_t i = 0; i < n; ++i) {
    glm::vec3 f = fill[i] + glm::vec3(membrane.v[3 * i], membrane.v[3 * i + 1], membrane.v[3 * i + 2]);
    if (!reflection.weight.empty() && reflection.weight[i] > 0.0f)  // 3.
      f = glm::mix(f, in.colour[reflection.image[i]], reflection.weight[i]);
    fill[i] = glm::max(f, glm::vec3(0.0f));
  }
  std::vector<float> distrust = distrustOf(in, fill, reflection);
  return {std::move(fill), std::move(distrust)};
}

// Islands: sure texels in patches under a 200th of the map (what a grazing
// view sees of an ear's rim or of hair beside it, a collar below the jaw).
// Their colours may be right, but they are no boundary for the fill to keep
// to: the fill runs over them and they keep half their weight.
Image8 withoutIslands(const Image8& map) {
  const int w = map.width, h = map.height;
  const size_t n = size_t(w) * size_t(h);
  cv::Mat sure(h, w, CV_8U), labels, stats, centroids;
  for (size_t i = 0; i < n; ++i) sure.data[i] = map.pixels[4 * i + 3] == 255 ? 255 : 0;
  const int count = cv::connectedComponentsWithStats(sure, labels, stats, centroids, 8, CV_32S);
  Image8 out = map;
  for (size_t i = 0; i < n; ++i) {
    if (!sure.data[i]) continue;
    const int l = labels.at<int>(int(i / size_t(w)), int(i % size_t(w)));
    if (l > 0 && l < count && double(stats.at<int>(l, cv::CC_STAT_AREA)) * 200.0 >= double(n)) continue;
    out.pixels[4 * i + 3] = 128;
  }
  return out;
}

}  // namespace

float decodeMapValue(uint8_t v) { return decodeTable()[v]; }

uint8_t encodeMapValue(float linear) {
  return uint8_t(std::lround(std::sqrt(std::clamp(linear, 0.0f, 1.0f)) * 255.0f));
}

Image8 completeMap(const Image8& input, std::span<const uint8_t> detailSource, const CompletionOptions& options,
                   CompletionStats* stats) {
  const auto n = size_t(input.width) * size_t(input.height);
  if (input.empty()) throw Error(ErrorKind::InvalidInput, "map completion: the map is empty");
  if (!detailSource.empty() && detailSource.size() != n)
    throw Error(ErrorKind::InvalidInput, "map completion: the detail mask is not the map's size");
  if (input.width > 65535 || input.height > 65535)
    throw Error(ErrorKind::Limit, "map completion: the map is larger than 65535 texels a side");
  CompletionStats local;
  CompletionStats& st = stats ? *stats : local;
  const Image8 map = withoutIslands(input);
  Image8 out = map;
  bool anyUnsure = false;
  for (size_t i = 3; i < map.pixels.size() && !anyUnsure; i += 4) anyUnsure = map.pixels[i] != 255;
  if (!anyUnsure) {
    st.seen = 1.0;
    return out;
  }
  const int factor =
      std::max(1, (std::max(map.width, map.height) + options.workingSide - 1) / std::max(options.workingSide, 1));
  Work work = downsample(map, detailSource, factor);
  work.detail = options.detail;
  work.detailScale = options.detailScale;
  const Fill fill = fillOf(work, options, st);
  // Specks: sure texels in runs of one or two (a grazing view's stray
  // texels, an ear's fold) are no boundary the fill keeps to: they are
  // filled like the rest, at half their confidence.
  {
    cv::Mat sure(map.height, map.width, CV_8U), opened;
    for (size_t i = 0; i < n; ++i) sure.data[i] = map.pixels[4 * i + 3] == 255 ? 255 : 0;
    cv::morphologyEx(sure, opened, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
    for (size_t i = 0; i < n; ++i)
      if (sure.data[i] && !opened.data[i]) out.pixels[4 * i + 3] = 128;
  }
  // 4. At full size: confidence x the photographs + (1 - confidence) x the
  // fill (bilinear, wrapping in x). By a large gap's boundary, where the fill
  // is the seen side's mirror image, a grazing texel whose photographs
  // stray from it (over a few texels: the photograph's own edge, a shadow
  // line or the background beyond the face, not the skin's grain) keeps less
  // of them.
  const auto& decode = decodeTable();
  const int ww = work.width, wh = work.height;
  auto workAt = [&](int x, int y) {
    return glm::vec2((float(x) + 0.5f) / float(factor) - 0.5f, (float(y) + 0.5f) / float(factor) - 0.5f);
  };
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      uint8_t* p = out.at(x, y);
      if (p[3] == 255) continue;
      const glm::vec2 at = workAt(x, y);
      const glm::vec3 f = bilinearWrapped(fill.colour, ww, wh, at.x, at.y);
      float c = float(p[3]) / 255.0f;
      if (c > 0.0f && !fill.distrust.empty()) c *= 1.0f - bilinearWrapped(fill.distrust, ww, wh, at.x, at.y);
      for (int k = 0; k < 3; ++k) p[k] = encodeMapValue(c * decode[p[k]] + (1.0f - c) * f[k]);
    }
  return out;
}

}  // namespace facestyler
