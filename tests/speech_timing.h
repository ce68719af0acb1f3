// Timing helpers for the lip-sync tests: silences in a sound (from its energy
// envelope alone) and neutral-mouth runs in a FAP stream.
#pragma once

#include "fap/fap_file.h"

#include <vector>

namespace facestyler::test {

struct Interval {
  double start = 0.0, end = 0.0;  // seconds
};

// Pauses inside the sound: runs of 10 ms windows whose RMS is below 3% of
// the loud windows' level, at least `minSeconds` long, not touching either end.
std::vector<Interval> silences(const std::vector<float>& samples, int sampleRate, double minSeconds = 0.12);

// Runs of frames whose dominant viseme is 0 (a neutral mouth), at least
// `minFrames` long, not touching either end: [first frame, one past last) / fps.
std::vector<Interval> neutralRuns(const FapStream& stream, size_t minFrames = 3);

// For each interval of `a`, the one of `b` it overlaps most (nullptr if none).
std::vector<const Interval*> matchIntervals(const std::vector<Interval>& a, const std::vector<Interval>& b);

}  // namespace facestyler::test
