// A speech's phoneme timeline as an MPEG-4 FAP stream: visemes (FAP 1) with
// co-articulation, natural blinks and small head motion, and an optional
// expression (FAP 2). The stream is an ordinary FapStream: written with
// writeFap, played by the player and the viewer like any FAP file.
#pragma once

#include "fap/fap_file.h"
#include "speech/synthesis.h"

#include <cstdint>
#include <string_view>
#include <vector>

namespace facestyler {

// A viseme that becomes the dominant mouth shape at `seconds`.
struct VisemeKey {
  double seconds = 0.0;
  int viseme = 0;  // 0..14
};

// The sound's silences: runs of 10 ms windows whose RMS stays under 5% of the
// windows' 95th percentile: before the first sound and after the last (any
// length), and pauses of 150 ms or more between, each from where the sound
// falls under 1% to where it rises over it again (the run itself where it
// never does). None in a sound that is all silence or has no samples.
struct SoundPause {
  double start = 0.0, end = 0.0;  // seconds
  bool leading = false, trailing = false;
};
inline constexpr double kPauseLevel = 0.05;
inline constexpr double kShortestPause = 0.150;
inline constexpr double kQuietLevel = 0.01;  // a pause's edges: where the sound falls under 1%
std::vector<SoundPause> soundPauses(const Speech& speech);

// A shape that ends a pause has its key this far before the sound returns:
// its blend (speechFapStream: 40 ms either side, taken half a frame early)
// starts about 80 ms before the sound at 25 fps, never more than 120.
inline constexpr double kOnsetLead = 0.020;
// A key within this of the sound's return is that sound's own onset and
// stays (its blend then starts at most ~120 ms before the sound at 25 fps).
inline constexpr double kAnticipation = 0.060;

// The speech's visemes in time: one key per change of mouth shape; glottal
// phonemes take the next phoneme's shape; the last key is silence. Through
// the sound's pauses (soundPauses) the mouth rests, whatever the phonemes
// say: a recording's phonemes come from matching it with a synthesis, which
// may hold a word's first or last shape through a silence.
std::vector<VisemeKey> visemeTrack(const Speech& speech);

// The viseme in force at `seconds` on a track: the last key at or before it (0 before the first).
int visemeAt(const std::vector<VisemeKey>& track, double seconds);

struct Emotion {
  int expression = 0;      // 0 = none, 1..6 as FAP 2 (joy, sadness, anger, fear, disgust, surprise)
  double intensity = 0.0;  // 0..1
};

// "joy", "joy:0.6", "surprise:1" (names as expressionName); throws
// facestyler::Error naming what is wrong.
Emotion parseEmotion(std::string_view text);

struct SpeechAnimationOptions {
  double fps = 25.0;
  Emotion emotion;
  bool blinks = true;
  bool headMotion = true;
  uint64_t seed = 1;  // blinks and head motion are pseudo-random, repeatable
};

// The FAP stream for `track`, ceil(seconds x fps) + 1 frames: frame n shows
// time n / fps. Each change of viseme is a blend centred on its key, over up
// to 80 ms, shorter where neighbours are closer, so the mouth moves through
// shapes instead of jumping; the new shape is dominant from the first frame
// within half a frame of its key (lip shape within +-20 ms of the sound at 25 fps).
FapStream speechFapStream(const std::vector<VisemeKey>& track, double seconds, const SpeechAnimationOptions& options);

// The dominant viseme in a FAP 1 frame (select1 if blend >= 32, else select2).
int dominantViseme(const FapFrame& frame);

}  // namespace facestyler
