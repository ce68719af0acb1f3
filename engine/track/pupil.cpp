#include "track/pupil.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace facestyler {

namespace {

bool inside(const std::array<glm::vec2, 6>& poly, glm::vec2 p) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i].y > p.y) != (poly[j].y > p.y) &&
        p.x < (poly[j].x - poly[i].x) * (p.y - poly[i].y) / (poly[j].y - poly[i].y) + poly[i].x)
      in = !in;
  return in;
}

}  // namespace

std::optional<EyeLook> findPupil(const GreyImage& frame, const Landmarks68& lm, int first) {
  std::array<glm::vec2, 6> poly{};
  for (int k = 0; k < 6; ++k) poly[size_t(k)] = lm[size_t(first) + size_t(k)];
  const glm::vec2 a = poly[0], b = poly[3];
  const float width = glm::length(b - a);
  const float gap = 0.5f * (glm::length(poly[1] - poly[5]) + glm::length(poly[2] - poly[4]));
  EyeLook look;
  look.opening = gap / std::max(width, 1.0f);
  if (width < 8.0f || look.opening < 0.12f) return std::nullopt;
  glm::vec2 lo = poly[0], hi = poly[0];
  for (const glm::vec2& p : poly) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const int x0 = std::max(0, int(lo.x)), x1 = std::min(frame.width - 1, int(std::ceil(hi.x)));
  const int y0 = std::max(0, int(lo.y)), y1 = std::min(frame.height - 1, int(std::ceil(hi.y)));
  struct Sample {
    int x, y;
    uint8_t v;
  };
  std::vector<Sample> samples;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      if (inside(poly, {float(x) + 0.5f, float(y) + 0.5f}))
        samples.push_back({x, y, frame.pixels[size_t(y) * size_t(frame.width) + size_t(x)]});
  if (samples.size() < 12) return std::nullopt;
  // The darkest quarter of the opening, weighted by how far below its edge.
  std::vector<uint8_t> values;
  values.reserve(samples.size());
  for (const Sample& s : samples) values.push_back(s.v);
  std::nth_element(values.begin(), values.begin() + long(values.size() / 4), values.end());
  const float threshold = float(values[values.size() / 4]) + 1.0f;
  glm::vec2 sum(0.0f);
  float weight = 0.0f;
  for (const Sample& s : samples)
    if (float(s.v) < threshold) {
      const float w = threshold - float(s.v);
      sum += w * glm::vec2(float(s.x) + 0.5f, float(s.y) + 0.5f);
      weight += w;
    }
  if (!(weight > 0.0f)) return std::nullopt;
  const glm::vec2 c = sum / weight;
  const glm::vec2 axis = (b - a) / width, normal(-axis.y, axis.x);
  look.across = glm::dot(c - a, axis) / width;
  look.down = glm::dot(c - 0.5f * (a + b), normal) / width;
  return look;
}

}  // namespace facestyler
