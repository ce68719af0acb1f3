// Lips at rest in silence: in a recording's pauses (before the first word,
// after the last, and 150 ms or more between) the mouth rests, and opens no
// earlier than about 120 ms before the sound comes back; where the voice is
// loud the mouth is open. Measured frame by frame on the FAP stream against
// the sound itself: a recording of another voice, slower, with a speaker's
// pauses spliced in and a quiet room's noise, matched to its transcript (as
// `say TEXT --audio CLIP` does), and speech from text with its own pauses.
#include "fap/fap_file.h"
#include "speech/forced_alignment.h"
#include "speech/speech_animation.h"
#include "speech/synthesis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <string_view>
#include <vector>

using namespace facestyler;

namespace {

constexpr const char* kText =
    "Unless the weather turns, we will walk along the river this afternoon. Bring a coat and a flask of tea. "
    "Then we can sit by the old mill and watch the boats go by.";

// What each video frame shows of the sound: the RMS over 40 ms around it.
std::vector<double> frameLoudness(const Speech& speech, double fps, size_t frames) {
  std::vector<double> out(frames, 0.0);
  const auto half = int64_t(0.020 * speech.sampleRate);
  for (size_t n = 0; n < frames; ++n) {
    const auto centre = int64_t(double(n) / fps * speech.sampleRate);
    const int64_t a = std::max<int64_t>(0, centre - half),
                  b = std::min<int64_t>(int64_t(speech.samples.size()), centre + half);
    double sum = 0.0;
    for (int64_t i = a; i < b; ++i) sum += double(speech.samples[size_t(i)]) * double(speech.samples[size_t(i)]);
    out[n] = b > a ? std::sqrt(sum / double(b - a)) : 0.0;
  }
  return out;
}

struct RestMeasure {
  int pauseFrames = 0, closedInPauses = 0, loudFrames = 0, openWhenLoud = 0;
  int earlyOpenings = 0;  // pause frames more than 120 ms before the sound returns, yet open
  double closedShare() const { return pauseFrames ? double(closedInPauses) / pauseFrames : 0.0; }
  double openShare() const { return loudFrames ? double(openWhenLoud) / loudFrames : 0.0; }
};

// The measure: pause frames are runs under 5% of the frames' 95th
// percentile lasting 150 ms or more (or touching either end); loud frames are
// at 30% of it or more. Open: a viseme other than none or p/b/m.
RestMeasure measure(const Speech& speech, const FapStream& stream) {
  const std::vector<double> loud = frameLoudness(speech, stream.fps, stream.frames.size());
  std::vector<double> sorted = loud;
  std::sort(sorted.begin(), sorted.end());
  const double p95 = sorted[size_t(0.95 * double(sorted.size() - 1))];
  const auto open = [&](size_t n) {
    const int v = dominantViseme(stream.frames[n]);
    return v != 0 && v != 1;
  };
  RestMeasure m;
  const size_t count = loud.size();
  for (size_t i = 0; i < count;) {
    if (loud[i] >= 0.05 * p95) {
      if (loud[i] >= 0.30 * p95) {
        ++m.loudFrames;
        m.openWhenLoud += open(i) ? 1 : 0;
      }
      ++i;
      continue;
    }
    size_t j = i;
    while (j < count && loud[j] < 0.05 * p95) ++j;
    if (i == 0 || j == count || double(j - i) / stream.fps >= 0.150) {
      for (size_t n = i; n < j; ++n) {
        ++m.pauseFrames;
        const bool isOpen = open(n);
        m.closedInPauses += isOpen ? 0 : 1;
        if (isOpen && j<count&& double(j - n) / stream.fps> 0.120 + 0.5 / stream.fps) ++m.earlyOpenings;
      }
    }
    i = j;
  }
  return m;
}

void expectRest(const RestMeasure& m, const char* what) {
  std::printf("%s: closed in %d of %d pause frames (%.0f%%), open in %d of %d loud frames (%.0f%%), %d early\n", what,
              m.closedInPauses, m.pauseFrames, 100.0 * m.closedShare(), m.openWhenLoud, m.loudFrames,
              100.0 * m.openShare(), m.earlyOpenings);
  EXPECT_GE(m.pauseFrames, 20) << what;
  EXPECT_GE(m.closedShare(), 0.85) << what;
  EXPECT_GE(m.openShare(), 0.85) << what;
  EXPECT_EQ(m.earlyOpenings, 0) << what;
}

SpeechAnimationOptions mouthOnly() {
  SpeechAnimationOptions o;
  o.blinks = false;
  o.headMotion = false;
  return o;
}

}  // namespace

TEST(LipsAtRest, ARecordingsPausesRestTheMouth) {
  const Speech transcript = synthesize(kText);
  Speech recording = synthesize(kText, SpeechOptions{"en+m3", 140});
  const int rate = recording.sampleRate;
  // A speaker's pauses: 0.35 s before the first word, 0.5 s before the second
  // sentence, 0.45 s before the third and inside it (before "watch"), 0.4 s after the last.
  const auto pause = [&](int64_t at, double seconds) {
    recording.samples.insert(recording.samples.begin() + at, size_t(seconds * rate), int16_t(0));
  };
  const auto wordAt = [&](const char* word) {  // the sample where `word` starts, by its place in the text
    const int offset = int(std::string_view(kText).find(word));
    for (size_t i = 0; i < recording.wordOffsets.size(); ++i)
      if (recording.wordOffsets[i] == offset) return recording.wordStarts[i];
    ADD_FAILURE() << "no word starts at \"" << word << "\"";
    return int64_t(0);
  };
  std::vector<int64_t> cuts = {wordAt("Bring"), wordAt("Then"), wordAt("watch")};
  std::sort(cuts.rbegin(), cuts.rend());
  pause(int64_t(recording.samples.size()), 0.4);
  pause(cuts[0], 0.45);
  pause(cuts[1], 0.45);
  pause(cuts[2], 0.5);
  pause(0, 0.35);
  std::mt19937 rng(11);
  std::normal_distribution<float> noise(0.0f, 20.0f);  // a quiet room, about -64 dB under full scale
  for (int16_t& s : recording.samples) s = int16_t(std::clamp(float(s) + noise(rng), -32768.0f, 32767.0f));

  const Speech aligned = alignToRecording(transcript, recording.samples);
  const FapStream stream = speechFapStream(visemeTrack(aligned), aligned.seconds(), mouthOnly());
  expectRest(measure(aligned, stream), "recording");
  // The pauses the engine found are the ones spliced in, and the two ends.
  const std::vector<SoundPause> found = soundPauses(aligned);
  int between = 0;
  for (const SoundPause& p : found) between += !p.leading && !p.trailing && p.end - p.start >= 0.4 ? 1 : 0;
  EXPECT_GE(between, 3);
  ASSERT_FALSE(found.empty());
  EXPECT_TRUE(found.front().leading);
  EXPECT_NEAR(found.front().end, 0.35, 0.05);
  EXPECT_TRUE(found.back().trailing);
}

TEST(LipsAtRest, SpeechFromTextRestsAtItsOwnPauses) {
  const Speech speech = synthesize("Wait. Listen to me, please. We are leaving now, before the rain comes.");
  const FapStream stream = speechFapStream(visemeTrack(speech), speech.seconds(), mouthOnly());
  expectRest(measure(speech, stream), "text");
}

TEST(LipsAtRest, ShortGapsBetweenWordsKeepTheirShapesAndSilenceHasNoPauses) {
  // A run of words with no pause: the track is what the phonemes give.
  Speech speech = synthesize("mama made my moment");
  const std::vector<SoundPause> pauses = soundPauses(speech);
  for (const SoundPause& p : pauses) EXPECT_TRUE(p.leading || p.trailing) << p.start << " to " << p.end << " s";
  // All silence, or no sound: no pauses, and a track of phonemes is left alone.
  Speech silent;
  silent.samples.assign(22050, 0);
  EXPECT_TRUE(soundPauses(silent).empty());
  EXPECT_TRUE(soundPauses(Speech{}).empty());
}
