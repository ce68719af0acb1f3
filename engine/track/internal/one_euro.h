// The one-euro filter (Casiez, Roussel and Vogel, CHI 2012): a low-pass whose
// cut-off rises with the signal's speed, so a still face does not jitter and
// a blink or a turn is not smeared. Its delay at rest is about
// 1 / (2 pi minCutoff) seconds, less as the signal moves.
#pragma once

namespace facestyler {

struct OneEuroSettings {
  double minCutoff = 1.5;         // Hz, at rest
  double beta = 0.02;             // cut-off gained per unit of speed (units per second)
  double derivativeCutoff = 1.0;  // Hz, for the speed estimate
};

class OneEuroFilter {
public:
  explicit OneEuroFilter(const OneEuroSettings& settings = {}) : s_(settings) {}
  // The filtered value of `x` sampled `dt` seconds after the last sample.
  double operator()(double x, double dt);
  void reset() { started_ = false; }
  // The delay at rest, seconds.
  double restDelay() const;

private:
  OneEuroSettings s_;
  bool started_ = false;
  double x_ = 0.0, dx_ = 0.0;
};

}  // namespace facestyler
