// The features forced alignment matches: MFCCs (25 ms frames every 10 ms, 26
// mel bands from 80 Hz to 8 kHz, 13 cepstra and their deltas over +-2 frames),
// each dimension normalised over the utterance to zero mean and unit variance,
// so a speaker's and a channel's colour fall away.
#pragma once

#include <cstdint>
#include <vector>

namespace facestyler {

struct SpeechFeatures {
  static constexpr int kDims = 26;
  int64_t frames = 0;
  std::vector<float> values;  // frames x kDims, row after row
  const float* row(int64_t i) const { return values.data() + i * kDims; }
};

// Mono samples at `sampleRate` (at least 8 kHz): one row per 10 ms. Memory:
// 104 bytes a frame, 10.4 kB a second of sound.
SpeechFeatures speechFeatures(const std::vector<int16_t>& samples, int sampleRate);

}  // namespace facestyler
