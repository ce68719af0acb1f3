// The eye opening in a front view: the upper and lower eyelid margins as
// parabolas through the outer corner, the lid's midpoint and the inner corner.
// Used to open the generic head's eyes and to cut the iris from the photo.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace facestyler {

struct LidCurve {
  float a = 0, b = 0, c = 0;  // y = (a x + b) x + c
  static LidCurve through(glm::vec2 p0, glm::vec2 p1, glm::vec2 p2) {
    const double x0 = p0.x, x1 = p1.x, x2 = p2.x;
    const double d = (x0 - x1) * (x0 - x2) * (x1 - x2);
    if (std::abs(d) < 1e-12) return {0.0f, 0.0f, p1.y};
    const double A = (x2 * (p1.y - p0.y) + x1 * (p0.y - p2.y) + x0 * (p2.y - p1.y)) / d;
    const double B = (x2 * x2 * (p0.y - p1.y) + x1 * x1 * (p2.y - p0.y) + x0 * x0 * (p1.y - p2.y)) / d;
    const double C = (x1 * x2 * (x1 - x2) * p0.y + x2 * x0 * (x2 - x0) * p1.y + x0 * x1 * (x0 - x1) * p2.y) / d;
    return {float(A), float(B), float(C)};
  }
  float operator()(float x) const { return (a * x + b) * x + c; }
};

struct EyeOpening {
  LidCurve first, second;  // the two lids (either order)
  float xLo = 0, xHi = 0;
  EyeOpening(glm::vec2 outer, glm::vec2 lidA, glm::vec2 inner, glm::vec2 lidB)
      : first(LidCurve::through(outer, lidA, inner)),
        second(LidCurve::through(outer, lidB, inner)),
        xLo(std::min(outer.x, inner.x)),
        xHi(std::max(outer.x, inner.x)) {}
  // Inside the opening, `margin` in from the lids and corners.
  bool contains(glm::vec2 p, float margin = 0.0f) const {
    if (p.x <= xLo + margin || p.x >= xHi - margin) return false;
    const float y0 = first(p.x), y1 = second(p.x);
    return p.y > std::min(y0, y1) + margin && p.y < std::max(y0, y1) - margin;
  }
};

}  // namespace facestyler
