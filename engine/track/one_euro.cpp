#include "track/internal/one_euro.h"

#include <cmath>
#include <numbers>

namespace facestyler {

namespace {
double smoothing(double cutoff, double dt) {
  const double tau = 1.0 / (2.0 * std::numbers::pi * cutoff);
  return 1.0 / (1.0 + tau / dt);
}
}  // namespace

double OneEuroFilter::operator()(double x, double dt) {
  if (!started_ || !(dt > 0.0)) {
    started_ = true;
    x_ = x;
    dx_ = 0.0;
    return x;
  }
  const double dx = (x - x_) / dt;
  dx_ += smoothing(s_.derivativeCutoff, dt) * (dx - dx_);
  const double cutoff = s_.minCutoff + s_.beta * std::abs(dx_);
  x_ += smoothing(cutoff, dt) * (x - x_);
  return x_;
}

double OneEuroFilter::restDelay() const { return 1.0 / (2.0 * std::numbers::pi * s_.minCutoff); }

}  // namespace facestyler
