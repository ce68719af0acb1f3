#include "track/internal/stream_shaper.h"

#include <algorithm>
#include <cmath>

namespace facestyler::track_internal {

namespace {
bool isMouthFap(int n) { return n == 3 || (n >= 4 && n <= 13) || (n >= 51 && n <= 60); }
}  // namespace

StreamShaper::StreamShaper()
    : filters_(kFapCount, OneEuroFilter(kFilter)),
      moveFilters_{OneEuroFilter(kFilter), OneEuroFilter(kFilter), OneEuroFilter(kFilter)} {
  for (int n : trackedFaps()) {
    const double scale = n >= 48 && n <= 50 ? 10000.0 : (n >= 23 && n <= 26 ? 10000.0 : 300.0);
    const double cutoff = n >= 19 && n <= 22 ? kLidCutoff : kFilter.minCutoff;
    filters_[size_t(n - 1)] = OneEuroFilter({cutoff, kFilter.beta / scale * 100.0, kFilter.derivativeCutoff});
  }
}

void StreamShaper::step(const TrackedFrame& f, double t, double dt, FapValues& out, glm::vec3& move) {
  const std::vector<int>& channels = trackedFaps();
  FapValues v{};
  move = heldMove_;
  if (f.found) {
    v = f.face.faps;
    if (f.mouthHidden)
      for (int n : channels)
        if (isMouthFap(n)) v[size_t(n - 1)] = mouthHeld_[size_t(n - 1)];
    move = f.face.translation;
    lostSince_ = -1.0;
    if (!f.eyes[0] && !f.eyes[1] && wasFound_)  // eyes shut or unseen: the gaze held
      for (int n : {23, 24, 25, 26}) v[size_t(n - 1)] = held_[size_t(n - 1)];
  } else {
    if (lostSince_ < 0.0) lostSince_ = t;
    const double since = t - lostSince_;
    const float keep = float(std::clamp(1.0 - (since - kHoldSeconds) / kRelaxSeconds, 0.0, 1.0));
    for (int n : channels) v[size_t(n - 1)] = held_[size_t(n - 1)] * keep;
  }
  out = FapValues{};
  for (int n : channels) out[size_t(n - 1)] = float(filters_[size_t(n - 1)](double(v[size_t(n - 1)]), dt));
  for (int c = 0; c < 3; ++c) move[c] = float(moveFilters_[size_t(c)](double(move[c]), dt));
  if (f.found) {
    held_ = v;
    heldMove_ = move;
    if (!f.mouthHidden) mouthHeld_ = v;
    wasFound_ = true;
  }
}

FapFrame StreamShaper::frameOf(long long number, const FapValues& values) {
  FapFrame frame;
  frame.number = number;
  for (int n : trackedFaps()) {
    frame.mask[size_t(n - 1)] = true;
    frame.value[size_t(n - 1)] = int32_t(std::lround(values[size_t(n - 1)]));
  }
  return frame;
}

}  // namespace facestyler::track_internal
