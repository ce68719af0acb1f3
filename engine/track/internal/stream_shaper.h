// From tracked frames to the frames a FAP stream holds, the same way offline
// (trackVideo) and live (LiveTracker): a lost face held, then relaxed to
// neutral; the mouth held while something covers it; the gaze held while the
// eyes are shut; every channel through its one-euro filter.
#pragma once

#include "fap/fap_file.h"
#include "track/internal/one_euro.h"
#include "track/video_track.h"

#include <array>
#include <vector>

namespace facestyler::track_internal {

inline constexpr double kHoldSeconds = 0.2, kRelaxSeconds = 0.5;  // a lost face: held, then back to neutral
inline const OneEuroSettings kFilter{1.5, 0.02, 1.0};
inline constexpr double kLidCutoff = 5.0;  // Hz: blinks last a fifth of a second (32 ms of delay)

class StreamShaper {
public:
  StreamShaper();
  // The values shown at `t` seconds, `dt` after the last, from frame `f`.
  void step(const TrackedFrame& f, double t, double dt, FapValues& out, glm::vec3& move);
  // The stream's frame `number` holding the tracked FAPs of `values`.
  static FapFrame frameOf(long long number, const FapValues& values);
  static double restDelay() { return OneEuroFilter(kFilter).restDelay(); }

private:
  std::vector<OneEuroFilter> filters_;
  std::array<OneEuroFilter, 3> moveFilters_;
  FapValues held_{}, mouthHeld_{};
  glm::vec3 heldMove_{0.0f};
  double lostSince_ = -1.0;
  bool wasFound_ = false;
};

}  // namespace facestyler::track_internal
