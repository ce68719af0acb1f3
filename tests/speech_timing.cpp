#include "speech_timing.h"

#include "speech/speech_animation.h"

#include <algorithm>
#include <cmath>

namespace facestyler::test {

std::vector<Interval> silences(const std::vector<float>& samples, int sampleRate, double minSeconds) {
  const size_t window = size_t(std::max(1, sampleRate / 100));
  std::vector<double> rms;
  for (size_t at = 0; at + window <= samples.size(); at += window) {
    double sum = 0.0;
    for (size_t i = at; i < at + window; ++i) sum += double(samples[i]) * samples[i];
    rms.push_back(std::sqrt(sum / double(window)));
  }
  if (rms.empty()) return {};
  std::vector<double> sorted = rms;
  std::sort(sorted.begin(), sorted.end());
  const double loud = sorted[size_t(double(sorted.size() - 1) * 0.9)];
  const double threshold = std::max(1e-4, 0.03 * loud);
  std::vector<Interval> out;
  const double windowSeconds = double(window) / sampleRate;
  size_t i = 0;
  while (i < rms.size()) {
    if (rms[i] >= threshold) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j < rms.size() && rms[j] < threshold) ++j;
    const Interval run{double(i) * windowSeconds, double(j) * windowSeconds};
    if (i > 0 && j < rms.size() && run.end - run.start >= minSeconds) out.push_back(run);
    i = j;
  }
  return out;
}

std::vector<Interval> neutralRuns(const FapStream& stream, size_t minFrames) {
  std::vector<Interval> out;
  const size_t n = stream.frames.size();
  size_t i = 0;
  while (i < n) {
    if (dominantViseme(stream.frames[i]) != 0) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j < n && dominantViseme(stream.frames[j]) == 0) ++j;
    if (i > 0 && j < n && j - i >= minFrames) out.push_back({double(i) / stream.fps, double(j) / stream.fps});
    i = j;
  }
  return out;
}

std::vector<const Interval*> matchIntervals(const std::vector<Interval>& a, const std::vector<Interval>& b) {
  std::vector<const Interval*> out;
  for (const Interval& x : a) {
    const Interval* best = nullptr;
    double bestOverlap = 0.0;
    for (const Interval& y : b) {
      const double overlap = std::min(x.end, y.end) - std::max(x.start, y.start);
      if (overlap > bestOverlap) bestOverlap = overlap, best = &y;
    }
    out.push_back(best);
  }
  return out;
}

}  // namespace facestyler::test
