#include "pipeline/fap_clock.h"

#include <cmath>

namespace facestyler {

void FapClock::advance(double seconds) {
  if (paused_ || frames_ == 0) return;
  position_ += seconds * fps_ * speed_;
  if (loop_) position_ = std::fmod(position_, double(frames_));
  else if (position_ > double(frames_)) position_ = double(frames_);
}

void FapClock::step(int frames) {
  paused_ = true;
  if (frames_ == 0) return;
  const long long n = (static_cast<long long>(position_) + frames) % static_cast<long long>(frames_);
  position_ = double(n < 0 ? n + static_cast<long long>(frames_) : n);
}

}  // namespace facestyler
