// Lip sync to a recording with a transcript: forced alignment. The transcript
// is synthesised (espeak-ng, any of its languages), which gives its phonemes
// and where they fall in the synthetic sound; the recording and the synthetic
// rendition are turned into MFCC features (25 ms frames every 10 ms, 26 mel
// bands, 13 cepstra and their deltas, each utterance normalised to zero mean
// and unit variance; speech/speech_features.h), and dynamic time warping finds
// the cheapest monotone match between the two, coarse to fine (FastDTW): both
// sounds halved until they are short enough to match whole, then each finer
// level matched in a corridor of +-24 of its frames around the coarser path.
// Time and memory are linear in the length: the step table holds ~85 bytes a
// 10 ms frame, the features and the path ~350 (together ~45 kB a second of
// sound, beside the two sounds' own 44 kB each), so an hour aligns as a
// minute does, sixty times over. Each phoneme and word start is carried through that match
// onto the recording.
#pragma once

#include "speech/synthesis.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace facestyler {

struct AlignmentOptions {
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
  size_t tableBytes = 0;  // the largest step table the match held (one byte a cell)
};

Speech alignToRecording(const Speech& synthetic, std::vector<int16_t> recording, const AlignmentOptions& options = {},
                        AlignmentQuality* quality = nullptr);

}  // namespace facestyler
