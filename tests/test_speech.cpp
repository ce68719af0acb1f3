// Text to speech, visemes in time, and lip sync: the FAP stream against the
// sound's phoneme events and, independently, against its energy envelope;
// then the same through an encoded MP4 and back.
#include "core/error.h"
#include "expect_error.h"
#include "fap/high_level.h"
#include "media/internal/media_probe.h"
#include "media/video_writer.h"
#include "speech/phoneme_visemes.h"
#include "speech/speech_animation.h"
#include "speech/synthesis.h"
#include "speech_timing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

using namespace facestyler;
using facestyler::test::Interval;
namespace fs = std::filesystem;

namespace {

// About 30 s of English at espeak-ng's default rate, with pauses at its commas and stops.
constexpr const char* kThirtySeconds =
    "The photographs of a person are projected onto a generic head. Each view is weighted by how directly it faces "
    "the surface, and the colours are blended into one map. Then the head is unrolled onto a cylinder, and the map "
    "is baked on the graphics card. The mouth opens, the eyes blink, and the head turns a little while it speaks. "
    "Every viseme follows the sound, frame by frame, from the first word to the last. Nothing drifts, nothing "
    "jumps, and the lips close for every p, b and m. When the sentence ends, the face comes to rest, and waits "
    "for the next line.";

const Speech& thirtySeconds() {
  static const Speech s = synthesize(kThirtySeconds);
  return s;
}

std::vector<float> toFloat(const std::vector<int16_t>& s) {
  std::vector<float> out(s.size());
  for (size_t i = 0; i < s.size(); ++i) out[i] = float(s[i]) / 32768.0f;
  return out;
}

// Least-squares slope of y over x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = double(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n, my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0.0, sxx = 0.0;
  for (size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxx > 0.0 ? sxy / sxx : 0.0;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("facestyler_speech_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

}  // namespace

TEST(PhonemeVisemes, FollowPlaceAndRounding) {
  EXPECT_EQ(visemeForPhoneme("p"), 1);
  EXPECT_EQ(visemeForPhoneme("m"), 1);
  EXPECT_EQ(visemeForPhoneme("v"), 2);
  EXPECT_EQ(visemeForPhoneme("θ"), 3);
  EXPECT_EQ(visemeForPhoneme("ð"), 3);
  EXPECT_EQ(visemeForPhoneme("d"), 4);
  EXPECT_EQ(visemeForPhoneme("ɡ"), 5);
  EXPECT_EQ(visemeForPhoneme("ŋ"), 5);
  EXPECT_EQ(visemeForPhoneme("ʃ"), 6);
  EXPECT_EQ(visemeForPhoneme("tʃ"), 6);  // affricates take the fricative's shape
  EXPECT_EQ(visemeForPhoneme("dʒ"), 6);
  EXPECT_EQ(visemeForPhoneme("ts"), 7);
  EXPECT_EQ(visemeForPhoneme("z"), 7);
  EXPECT_EQ(visemeForPhoneme("l"), 8);
  EXPECT_EQ(visemeForPhoneme("ɹ"), 9);
  EXPECT_EQ(visemeForPhoneme("ʁ"), 9);
  EXPECT_EQ(visemeForPhoneme("aʊ"), 10);   // a diphthong by its first sound
  EXPECT_EQ(visemeForPhoneme("ˈɑː"), 10);  // stress and length marks are skipped
  EXPECT_EQ(visemeForPhoneme("ə"), 11);
  EXPECT_EQ(visemeForPhoneme("ɪ"), 12);
  EXPECT_EQ(visemeForPhoneme("ɔ̃"), 13);  // nasalised
  EXPECT_EQ(visemeForPhoneme("ø"), 13);
  EXPECT_EQ(visemeForPhoneme("uː"), 14);
  EXPECT_EQ(visemeForPhoneme("w"), 14);
  EXPECT_EQ(visemeForPhoneme(""), 0);
  EXPECT_EQ(visemeForPhoneme("h"), -1);  // no shape of its own
}

TEST(VisemeTrack, MergesRepeatsAndGivesGlottalsTheNextShape) {
  Speech s;
  s.sampleRate = 1000;
  s.samples.assign(1000, 0);
  s.phonemes = {{"h", 100}, {"ɛ", 150}, {"l", 300}, {"n", 350}, {"oʊ", 400}, {"", 700}, {"", 800}};
  const std::vector<VisemeKey> keys = visemeTrack(s);
  ASSERT_EQ(keys.size(), 4u);
  EXPECT_DOUBLE_EQ(keys[0].seconds, 0.1);  // h, shaped as the vowel after it
  EXPECT_EQ(keys[0].viseme, 11);
  EXPECT_EQ(keys[1].viseme, 8);  // l and n: one key
  EXPECT_DOUBLE_EQ(keys[1].seconds, 0.3);
  EXPECT_EQ(keys[2].viseme, 13);
  EXPECT_EQ(keys[3].viseme, 0);
  EXPECT_DOUBLE_EQ(keys[3].seconds, 0.7);
}

TEST(SpeechStream, EachVisemeDominatesFromItsKeyAndBlendsIn) {
  const std::vector<VisemeKey> keys = {{0.11, 1}, {0.31, 10}, {0.53, 14}, {0.61, 0}};
  const FapStream s = speechFapStream(keys, 0.8, {});
  EXPECT_EQ(s.frames.size(), 21u);  // 0.8 s at 25 fps, and the face at rest
  for (const FapFrame& f : s.frames) {
    const double t = double(f.number) / 25.0;
    int expected = 0;
    for (const VisemeKey& k : keys)
      if (t >= k.seconds - 0.02) expected = k.viseme;  // from half a frame before the key
    EXPECT_EQ(dominantViseme(f), expected) << "at " << t << " s";
    EXPECT_TRUE(f.mask[0]);
    EXPECT_GE(f.viseme.blend, 0);
    EXPECT_LE(f.viseme.blend, 63);
  }
  // Co-articulation: at 0.28 s (30 ms before the key at 0.31) the next shape is already blending in.
  const FapFrame& f7 = s.frames[7];
  EXPECT_EQ(f7.viseme.select1, 10);
  EXPECT_EQ(f7.viseme.select2, 1);
  EXPECT_GT(f7.viseme.blend, 0);
  EXPECT_LT(f7.viseme.blend, 32);
  // Rounded vowel 80 ms long: its blend windows shrink so neighbours never overlap.
  FapValues state{};
  for (const FapFrame& f : s.frames) expandFrame(f, state);
}

TEST(SpeechStream, BlinksHeadMotionAndEmotion) {
  SpeechAnimationOptions o;
  o.emotion = parseEmotion("joy:0.6");
  const FapStream s = speechFapStream({{0.2, 10}, {19.5, 0}}, 20.0, o);
  std::vector<double> blinkStarts;
  int maxHead = 0, maxJoy = 0;
  for (size_t i = 0; i < s.frames.size(); ++i) {
    const FapFrame& f = s.frames[i];
    if (f.value[18] > 0 && (i == 0 || s.frames[i - 1].value[18] == 0)) blinkStarts.push_back(double(i) / s.fps);
    EXPECT_EQ(f.value[18], f.value[19]);  // both eyelids
    for (int k : {47, 48, 49}) maxHead = std::max(maxHead, std::abs(f.value[size_t(k)]));
    ASSERT_TRUE(f.mask[1]);
    EXPECT_EQ(f.expression.select1, 1);
    maxJoy = std::max(maxJoy, f.expression.intensity1);
  }
  ASSERT_GE(blinkStarts.size(), 3u);  // every 2 to 5.5 s
  ASSERT_LE(blinkStarts.size(), 10u);
  for (size_t i = 1; i < blinkStarts.size(); ++i) {
    EXPECT_GE(blinkStarts[i] - blinkStarts[i - 1], 1.9);
    EXPECT_LE(blinkStarts[i] - blinkStarts[i - 1], 5.7);
  }
  EXPECT_GT(maxHead, 500);                               // it moves
  EXPECT_LE(maxHead, 4500);                              // a little: under 2.6 degrees
  EXPECT_EQ(maxJoy, 38);                                 // 0.6 x 63, held while speaking
  EXPECT_LT(s.frames.front().expression.intensity1, 3);  // rising from neutral
  EXPECT_EQ(speechFapStream({{0.2, 10}}, 20.0, o).frames.size(), s.frames.size());
  // Repeatable: the same seed, the same stream.
  EXPECT_EQ(formatFap(speechFapStream({{0.2, 10}, {19.5, 0}}, 20.0, o)), formatFap(s));
}

TEST(SpeechStream, RefusesBadEmotionsAndRates) {
  std::string message;
  EXPECT_EQ(errorKindOf([] { parseEmotion("glee"); }, &message), ErrorKind::InvalidInput);
  EXPECT_NE(message.find("joy, sadness"), std::string::npos) << message;
  EXPECT_EQ(errorKindOf([] { parseEmotion("joy:1.5"); }), ErrorKind::InvalidInput);
  EXPECT_EQ(errorKindOf([] { parseEmotion("joy:x"); }), ErrorKind::InvalidInput);
  EXPECT_EQ(parseEmotion("surprise").expression, 6);
  SpeechAnimationOptions o;
  o.fps = 0;
  EXPECT_EQ(errorKindOf([&] { speechFapStream({}, 1.0, o); }), ErrorKind::InvalidInput);
}

TEST(Synthesis, SpeaksWithPhonemeEventsInOrder) {
  const Speech s = synthesize("Hello world, how are you?");
  EXPECT_EQ(s.sampleRate, 22050);
  EXPECT_GT(s.seconds(), 0.8);
  EXPECT_LT(s.seconds(), 3.0);
  ASSERT_GE(s.phonemes.size(), 10u);
  for (size_t i = 1; i < s.phonemes.size(); ++i) EXPECT_GE(s.phonemes[i].sample, s.phonemes[i - 1].sample);
  EXPECT_EQ(s.wordStarts.size(), 5u);
  EXPECT_EQ(s.phonemes.front().ipa, "h");
  int loud = 0;
  for (int16_t x : s.samples) loud = std::max(loud, std::abs(int(x)));
  EXPECT_GT(loud, 3000);
  // A slower rate, a longer sound.
  EXPECT_GT(synthesize("Hello world, how are you?", {"en", 100}).seconds(), 1.4 * s.seconds());
}

TEST(Synthesis, SpeaksOtherLanguages) {
  for (const char* voice : {"de", "fr", "es"}) {
    const Speech s = synthesize("Guten Morgen, bonjour, buenos días.", {voice, 175});
    EXPECT_GT(s.seconds(), 1.0) << voice;
    size_t shaped = 0;
    for (const TimedPhoneme& p : s.phonemes) shaped += visemeForPhoneme(p.ipa) > 0;
    EXPECT_GT(shaped, 10u) << voice;
  }
}

TEST(Synthesis, RefusesEmptyTextUnknownVoicesAndBadRates) {
  std::string message;
  EXPECT_EQ(errorKindOf([] { synthesize(""); }, &message), ErrorKind::InvalidInput);
  EXPECT_NE(message.find("empty"), std::string::npos);
  EXPECT_EQ(errorKindOf([] { synthesize(" \n\t "); }), ErrorKind::InvalidInput);
  EXPECT_EQ(errorKindOf([] { synthesize("hello", {"xx-nonexistent", 175}); }, &message), ErrorKind::InvalidInput);
  EXPECT_NE(message.find("unknown voice 'xx-nonexistent'"), std::string::npos) << message;
  EXPECT_EQ(errorKindOf([] { synthesize("hello", {"en", 20}); }), ErrorKind::InvalidInput);
  EXPECT_EQ(errorKindOf([] { synthesize(std::string_view("a\0b", 3)); }), ErrorKind::InvalidInput);
  // The engine still works after refusals.
  EXPECT_GT(synthesize("yes").seconds(), 0.1);
}

// Every change of mouth shape in the stream lies within one frame (40 ms)
// after a phoneme of that shape starts in the sound, over 30 s, with no drift.
TEST(LipSync, VisemeOnsetsFollowThePhonemeEvents) {
  const Speech& speech = thirtySeconds();
  ASSERT_GT(speech.seconds(), 29.0);
  ASSERT_LT(speech.seconds(), 40.0);
  const FapStream stream = speechFapStream(visemeTrack(speech), speech.seconds(), {});
  // The mouth comes to rest where the sound falls silent, which may be before
  // the synthesiser's pause event: those rests are the pauses' test's (below).
  const std::vector<SoundPause> pauses = soundPauses(speech);
  const auto restsInAPause = [&](int v, double t) {
    return v == 0 && std::any_of(pauses.begin(), pauses.end(), [&](const SoundPause& p) {
             return t >= p.start - 0.5 / stream.fps - 1e-9 && t <= p.end;
           });
  };
  std::vector<double> times, errors;
  int rests = 0;
  for (size_t n = 1; n < stream.frames.size(); ++n) {
    const int v = dominantViseme(stream.frames[n]);
    if (v == dominantViseme(stream.frames[n - 1])) continue;
    const double t = double(n) / stream.fps;
    if (restsInAPause(v, t)) {
      ++rests;
      continue;
    }
    // The latest phoneme of this shape (glottals take the next one's) starting by
    // half a frame after t (a frame shows the shape whose onset is nearest).
    double best = -1.0;
    for (size_t i = 0; i < speech.phonemes.size(); ++i) {
      int pv = visemeForPhoneme(speech.phonemes[i].ipa);
      for (size_t j = i + 1; pv < 0; ++j)
        pv = j < speech.phonemes.size() ? visemeForPhoneme(speech.phonemes[j].ipa) : 0;
      const double pt = double(speech.phonemes[i].sample) / speech.sampleRate;
      if (pv == v && pt <= t + 0.5 / stream.fps + 1e-9) best = pt;
    }
    ASSERT_GE(best, 0.0) << "viseme " << v << " at " << t << " s has no phoneme";
    times.push_back(t);
    errors.push_back(t - best);
  }
  ASSERT_GT(times.size(), 150u);
  double worst = 0.0;
  for (size_t i = 0; i < errors.size(); ++i) {
    EXPECT_LE(std::abs(errors[i]), 0.040 + 1e-9) << "viseme onset at " << times[i] << " s";
    worst = std::max(worst, std::abs(errors[i]));
  }
  const double drift = std::abs(slope(times, errors)) * speech.seconds();
  EXPECT_LE(drift, 0.040);
  std::printf("%zu viseme onsets over %.1f s: worst %.1f ms from its phoneme, drift %.1f ms; %d rests at pauses\n",
              errors.size(), speech.seconds(), worst * 1000.0, drift * 1000.0, rests);
}

// Independently of the events: the pauses in the sound (its energy envelope)
// are the pauses of the mouth, within a frame, from the first to the last.
TEST(LipSync, MouthPausesMatchTheSoundsSilences) {
  const Speech& speech = thirtySeconds();
  const FapStream stream = speechFapStream(visemeTrack(speech), speech.seconds(), {});
  const std::vector<Interval> quiet = test::silences(toFloat(speech.samples), speech.sampleRate);
  const std::vector<Interval> neutral = test::neutralRuns(stream);
  ASSERT_GE(quiet.size(), 8u);
  const std::vector<const Interval*> match = test::matchIntervals(quiet, neutral);
  std::vector<double> times, offsets;
  for (size_t i = 0; i < quiet.size(); ++i) {
    ASSERT_NE(match[i], nullptr) << "silence at " << quiet[i].start << " s: the mouth keeps moving";
    for (const auto& [sound, mouth] :
         {std::pair{quiet[i].start, match[i]->start}, std::pair{quiet[i].end, match[i]->end}}) {
      // One frame, plus the envelope's 10 ms window.
      EXPECT_LE(std::abs(mouth - sound), 0.050) << "pause at " << sound << " s: the mouth's at " << mouth << " s";
      times.push_back(sound);
      offsets.push_back(mouth - sound);
    }
  }
  const double drift = std::abs(slope(times, offsets)) * speech.seconds();
  EXPECT_LE(drift, 0.040);
  double mean = 0.0;
  for (double o : offsets) mean += std::abs(o) / double(offsets.size());
  EXPECT_LE(mean, 0.025);
  std::printf("%zu pauses: mean |offset| %.1f ms, drift %.1f ms over %.1f s\n", quiet.size(), mean * 1000.0,
              drift * 1000.0, speech.seconds());
}

namespace {

// A video whose frame n is white while the stream's mouth moves and black while
// it rests, with the speech as its sound: what the player sees and hears.
ProbedMedia encodeAndProbe(const Speech& speech, const FapStream& stream, const fs::path& path) {
  VideoSettings settings;
  settings.width = 160;
  settings.height = 120;
  settings.fps = int(stream.fps);
  VideoWriter writer(path, settings, MonoAudio{speech.samples, speech.sampleRate});
  for (const FapFrame& f : stream.frames) writer.addFrame(Image8(160, 120, dominantViseme(f) ? 255 : 0));
  writer.finish();
  EXPECT_GT(writer.times().encodeSeconds, 0.0);
  return probeMedia(path);
}

}  // namespace

// Through the container and back: H.264 frames at n / fps, AAC sound starting
// at 0 (the encoder's priming trimmed), and the mouth's pauses, seen in the
// decoded pictures, on the decoded sound's silences.
TEST(LipSync, SurvivesEncodingAsMp4) {
  const Speech& speech = thirtySeconds();
  const FapStream stream = speechFapStream(visemeTrack(speech), speech.seconds(), {});
  const fs::path path = scratch("sync.mp4");
  const ProbedMedia m = encodeAndProbe(speech, stream, path);
  EXPECT_EQ(m.videoCodec, "h264");
  EXPECT_EQ(m.audioCodec, "aac");
  EXPECT_EQ(m.width, 160);
  ASSERT_EQ(m.videoFrameSeconds.size(), stream.frames.size());
  ASSERT_EQ(m.videoFrameLuma.size(), stream.frames.size());
  for (size_t n = 0; n < m.videoFrameSeconds.size(); ++n)
    ASSERT_NEAR(m.videoFrameSeconds[n], double(n) / stream.fps, 1e-3) << "frame " << n;
  EXPECT_EQ(m.sampleRate, speech.sampleRate);
  EXPECT_NEAR(m.audioStartSeconds, 0.0, 1e-3);
  EXPECT_NEAR(double(m.audio.size()) / m.sampleRate, speech.seconds(), 0.05);

  // The decoded sound's silences are the original's.
  const std::vector<Interval> original = test::silences(toFloat(speech.samples), speech.sampleRate);
  const std::vector<Interval> decoded = test::silences(m.audio, m.sampleRate);
  ASSERT_EQ(decoded.size(), original.size());
  for (size_t i = 0; i < decoded.size(); ++i) {
    EXPECT_NEAR(decoded[i].start, original[i].start, 0.015);
    EXPECT_NEAR(decoded[i].end, original[i].end, 0.015);
  }
  // Dark frames are the mouth's pauses; they sit on the decoded silences.
  FapStream seen;
  seen.fps = stream.fps;
  for (double luma : m.videoFrameLuma) {
    FapFrame f;
    f.mask[0] = true;
    f.viseme = {luma > 128.0 ? 1 : 0, luma > 128.0 ? 1 : 0, 63, true};
    seen.frames.push_back(f);
  }
  const std::vector<Interval> dark = test::neutralRuns(seen);
  const std::vector<const Interval*> match = test::matchIntervals(decoded, dark);
  std::vector<double> times, offsets;
  for (size_t i = 0; i < decoded.size(); ++i) {
    ASSERT_NE(match[i], nullptr) << "silence at " << decoded[i].start << " s: the video's mouth keeps moving";
    for (const auto& [sound, mouth] :
         {std::pair{decoded[i].start, match[i]->start}, std::pair{decoded[i].end, match[i]->end}}) {
      EXPECT_LE(std::abs(mouth - sound), 0.050) << "pause at " << sound << " s";
      times.push_back(sound);
      offsets.push_back(mouth - sound);
    }
  }
  EXPECT_LE(std::abs(slope(times, offsets)) * speech.seconds(), 0.040);
  fs::remove_all(path.parent_path());
}

TEST(Media, WavRoundTripsExactly) {
  MonoAudio audio{{0, 1000, -1000, 32767, -32768, 5}, 16000};
  const fs::path path = scratch("t.wav");
  writeWav(path, audio);
  const ProbedMedia m = probeMedia(path);
  EXPECT_EQ(m.audioCodec, "pcm_s16le");
  EXPECT_EQ(m.sampleRate, 16000);
  ASSERT_EQ(m.audio.size(), audio.samples.size());
  for (size_t i = 0; i < audio.samples.size(); ++i) EXPECT_FLOAT_EQ(m.audio[i], float(audio.samples[i]) / 32768.0f);
  EXPECT_TRUE(m.videoCodec.empty());
  fs::remove_all(path.parent_path());
}

TEST(Media, RefusesWhatCannotBeWritten) {
  std::string message;
  VideoSettings odd;
  odd.width = 161;
  EXPECT_EQ(errorKindOf([&] { VideoWriter w(scratch("odd.mp4"), odd, {}); }, &message), ErrorKind::InvalidInput);
  EXPECT_NE(message.find("odd.mp4"), std::string::npos) << message;
  EXPECT_EQ(errorKindOf([&] { VideoWriter w("/nonexistent-dir/x.mp4", VideoSettings{}, {}); }, &message),
            ErrorKind::Io);
  EXPECT_NE(message.find("/nonexistent-dir/x.mp4"), std::string::npos) << message;
  EXPECT_EQ(errorKindOf([&] { VideoWriter w(scratch("x.unknownext"), VideoSettings{}, {}); }, &message),
            ErrorKind::InvalidInput);
  EXPECT_EQ(errorKindOf([&] { writeWav("/nonexistent-dir/x.wav", MonoAudio{{1, 2}, 22050}); }), ErrorKind::Io);
  // A frame of the wrong size fails the writer, not the process.
  VideoSettings small;
  small.width = 32;
  small.height = 32;
  const fs::path path = scratch("wrong.mp4");
  EXPECT_EQ(errorKindOf(
                [&] {
                  VideoWriter w(path, small, {});
                  w.addFrame(Image8(64, 64));
                  w.finish();
                },
                &message),
            ErrorKind::InvalidInput);
  EXPECT_NE(message.find("64x64"), std::string::npos) << message;
  std::error_code ec;
  fs::remove_all(path.parent_path(), ec);
}

TEST(Media, ProbeNamesTheDamagedFile) {
  const fs::path path = scratch("damaged.mp4");
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fputs("not a video at all, only text", f);
    std::fclose(f);
  }
  std::string message;
  errorKindOf([&] { probeMedia(path); }, &message);
  EXPECT_NE(message.find("damaged.mp4"), std::string::npos) << message;
  fs::remove_all(path.parent_path());
}
