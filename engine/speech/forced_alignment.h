// Lip sync to a recording with a transcript: forced alignment. The transcript
// is synthesised (espeak-ng, any of its languages), which gives its phonemes
// and where they fall in the synthetic sound; the recording and the synthetic
// rendition are turned into MFCC features (25 ms frames every 10 ms, 26 mel
// bands, 13 cepstra and their deltas, each utterance normalised to zero mean
// and unit variance), and dynamic time warping finds the cheapest monotone
// match between the two within a band around the diagonal. Each phoneme and
// word start is carried through that match onto the recording.
#pragma once

#include "speech/synthesis.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace facestyler {

struct AlignmentOptions {
  // How far (seconds) the match may stray from the two sounds' proportional
  // timing, beyond their length difference: memory is frames x band.
  double bandSeconds = 4.0;
  std::function<void(double)> progress;  // 0..1 while matching
};

// `synthetic` is the transcript's synthesis; `recording` mono samples at
// synthetic.sampleRate. Returns the recording's Speech: its samples, with the
// synthetic phonemes and word starts placed on them.
// How well the two sounds matched: the mean distance between the normalised
// features of matched frames, and the share of the match's steps that are
// diagonal (both sounds advancing together). `confident` is false when too
// few are (the match wanders, holding one sound against many, as it does when
// the recording says something else) or the frames lie as far apart as
// unrelated sounds do (noise).
struct AlignmentQuality {
  double meanCost = 0.0;
  double diagonal = 0.0;
  bool confident = true;
};

Speech alignToRecording(const Speech& synthetic, std::vector<int16_t> recording, const AlignmentOptions& options = {},
                        AlignmentQuality* quality = nullptr);

// The MFCC features alignToRecording matches (one row of 26 per 10 ms frame),
// normalised; for the tests and the bench.
std::vector<std::vector<float>> speechFeatures(const std::vector<int16_t>& samples, int sampleRate);

}  // namespace facestyler
