// The second speech engine, CMU Flite: its voices speak, report each segment
// and word at its sample (the pauses it reports are silent in its sound),
// follow the rate, and stand beside espeak-ng's in one voice list.
#include "core/error.h"
#include "expect_error.h"
#include "speech/phoneme_visemes.h"
#include "speech/speech_animation.h"
#include "speech/synthesis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace facestyler;

namespace {

double rms(const std::vector<int16_t>& s, int64_t from, int64_t to) {
  double sum = 0.0;
  for (int64_t i = from; i < to; ++i) sum += double(s[size_t(i)]) * s[size_t(i)];
  return to > from ? std::sqrt(sum / double(to - from)) : 0.0;
}

constexpr const char* kLine = "Hello, my friend. Five big boats move slowly past the bridge.";

}  // namespace

TEST(Flite, SpeaksWithSegmentsWhosePausesAreSilent) {
  const Speech s = synthesize(kLine, {"flite:slt", 175});
  EXPECT_EQ(s.sampleRate, 16000);
  EXPECT_GT(s.seconds(), 2.0);
  ASSERT_GT(s.phonemes.size(), 30u);
  EXPECT_EQ(s.wordStarts.size(), 11u);
  for (size_t i = 1; i < s.phonemes.size(); ++i) EXPECT_GE(s.phonemes[i].sample, s.phonemes[i - 1].sample);
  for (size_t i = 1; i < s.wordStarts.size(); ++i) EXPECT_GT(s.wordStarts[i], s.wordStarts[i - 1]);
  // Inside each pause Flite reports (80 ms or longer), the sound is quiet;
  // a pause placed wrongly would hold speech.
  double speech = 0.0, pauses = 0.0;
  int pauseCount = 0;
  for (size_t i = 0; i + 1 < s.phonemes.size(); ++i) {
    const int64_t a = s.phonemes[i].sample, b = s.phonemes[i + 1].sample;
    if (s.phonemes[i].ipa.empty() && b - a >= s.sampleRate * 8 / 100) {
      pauses = std::max(pauses, rms(s.samples, a + (b - a) / 4, b - (b - a) / 4));
      ++pauseCount;
    } else if (!s.phonemes[i].ipa.empty()) {
      speech = std::max(speech, rms(s.samples, a, b));
    }
  }
  EXPECT_GE(pauseCount, 2);  // after "friend." and at the ends
  EXPECT_LT(pauses, 0.1 * speech);
  // Every segment is in the viseme table; the bilabials close the lips.
  int bilabials = 0;
  const std::vector<VisemeKey> track = visemeTrack(s);
  for (const TimedPhoneme& p : s.phonemes) {
    EXPECT_TRUE(lookUpViseme(p.ipa).known) << p.ipa;
    if (p.ipa != "m" && p.ipa != "b" && p.ipa != "p") continue;
    const double t = double(p.sample) / s.sampleRate;
    const VisemeKey* active = nullptr;
    for (const VisemeKey& k : track)
      if (k.seconds <= t + 1e-6) active = &k;
    ASSERT_NE(active, nullptr);
    EXPECT_EQ(active->viseme, 1) << p.ipa << " at " << t;
    ++bilabials;
  }
  EXPECT_GE(bilabials, 4);  // my, big, boats, move, bridge
}

TEST(Flite, FollowsTheRateAndEveryVoiceSpeaks) {
  const double normal = synthesize(kLine, {"flite:rms", 175}).seconds();
  const double fast = synthesize(kLine, {"flite:rms", 350}).seconds();
  EXPECT_LT(fast, 0.7 * normal);
  EXPECT_GT(fast, 0.35 * normal);
  for (const char* voice : {"flite:slt", "flite:rms", "flite:awb", "flite:kal16"})
    EXPECT_GT(synthesize("Good morning.", {voice, 175}).seconds(), 0.4) << voice;
}

TEST(Flite, ListedBesideEspeakAndRefusesUnknownVoices) {
  const std::vector<VoiceInfo> voices = listVoices();
  const auto has = [&](const std::string& name, const std::string& engine) {
    return std::any_of(voices.begin(), voices.end(),
                       [&](const VoiceInfo& v) { return v.name == name && v.engine == engine; });
  };
  EXPECT_TRUE(has("flite:slt", "flite"));
  EXPECT_TRUE(has("flite:awb", "flite"));
  EXPECT_TRUE(has("de", "espeak-ng"));
  EXPECT_TRUE(has("fr-fr", "espeak-ng"));
  EXPECT_TRUE(has("cmn-latn-pinyin", "espeak-ng"));
  std::string message;
  EXPECT_EQ(errorKindOf([] { synthesize("hello", {"flite:nobody", 175}); }, &message), ErrorKind::InvalidInput);
  EXPECT_NE(message.find("unknown voice 'flite:nobody' (Flite's voices: flite:slt, flite:rms"), std::string::npos)
      << message;
  EXPECT_EQ(errorKindOf([] { synthesize("   ", {"flite:slt", 175}); }), ErrorKind::InvalidInput);
}
