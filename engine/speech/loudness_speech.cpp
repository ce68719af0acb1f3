#include "speech/internal/loudness_speech.h"

#include "core/error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace facestyler {

Speech phonemesFromLoudness(const std::vector<int16_t>& samples, int sampleRate) {
  if (samples.empty()) throw Error(ErrorKind::InvalidInput, "the recording holds no sound");
  const size_t hop = size_t(std::max(1, sampleRate / 100));
  std::vector<double> level, bright;
  for (size_t at = 0; at < samples.size(); at += hop) {
    double sum = 0.0, diff = 0.0;
    const size_t end = std::min(samples.size(), at + 2 * hop);
    for (size_t i = at; i < end; ++i) {
      sum += double(samples[i]) * samples[i];
      if (i > at) diff += std::pow(double(samples[i]) - samples[i - 1], 2.0);
    }
    level.push_back(std::sqrt(sum / double(end - at)));
    bright.push_back(sum > 0 ? diff / sum : 0.0);  // high for hiss (s, f, sh), low for vowels
  }
  std::vector<double> sorted = level;
  std::sort(sorted.begin(), sorted.end());
  const double loud = std::max(sorted[sorted.size() * 95 / 100], 1.0);
  Speech out;
  out.sampleRate = sampleRate;
  std::string shape = "-";
  for (size_t f = 0; f < level.size(); ++f) {
    const double l = level[f] / loud;
    std::string now = l < 0.06 ? "" : bright[f] > 1.2 ? "s" : l > 0.45 ? "a" : "e";
    if (now != shape && (f % 4 == 0 || now.empty() || shape == "-")) {  // at most every 40 ms, silences at once
      out.phonemes.push_back({now, int64_t(f * hop)});
      shape = now;
    }
  }
  out.samples = samples;
  return out;
}

}  // namespace facestyler
