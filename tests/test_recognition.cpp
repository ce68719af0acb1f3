// Lip sync to a recording without its transcript: PocketSphinx's speech
// recognition, then alignment (English), and the loudness stand-in (other
// languages), checked against the phonemes the recording's own engine reports.
#include "core/error.h"
#include "expect_error.h"
#include "media/audio_decode.h"
#include "media/video_writer.h"
#include "speech/internal/loudness_speech.h"
#include "speech/internal/word_recognition.h"
#include "speech/phoneme_visemes.h"
#include "speech/recorded_speech.h"
#include "speech/speech_animation.h"
#include "speech/synthesis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <unistd.h>

using namespace facestyler;
namespace fs = std::filesystem;

namespace {

constexpr const char* kLine = "Please move the blue boxes over by the window before we leave for the beach.";

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("facestyler_recognition_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// The share of 10 ms frames where both tracks agree on speaking or silence.
double speechAgreement(const Speech& truth, const Speech& found) {
  const std::vector<VisemeKey> said = visemeTrack(truth), heard = visemeTrack(found);
  int agree = 0, frames = 0;
  for (double t = 0.0; t < truth.seconds(); t += 0.01, ++frames)
    agree += (visemeAt(said, t) == 0) == (visemeAt(heard, t) == 0);
  const double share = frames ? double(agree) / frames : 0.0;
  std::printf("speech/silence agreement: %.0f%%\n", 100.0 * share);
  return share;
}

bool closed(int viseme) { return viseme == 1; }

}  // namespace

TEST(Recognition, FindsTheLipClosuresOfAnEnglishRecordingWithoutItsText) {
  const Speech truth = synthesize(kLine, {"flite:slt", 160});
  const fs::path wav = scratch("line.wav");
  writeWav(wav, MonoAudio{truth.samples, truth.sampleRate});
  std::vector<std::string> notes;
  RecordingOptions options;
  options.note = [&](const std::string& n) { notes.push_back(n); };
  const Speech found = speechFromRecording(wav, "", options);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find(": no transcript: recognised as \"please"), std::string::npos) << notes[0];
  std::printf("%s\n", notes[0].c_str());
  EXPECT_NEAR(found.seconds(), truth.seconds(), 0.01);
  ASSERT_GT(found.phonemes.size(), 20u);
  // Each lip closure (p, b, m) the recording's own engine reports is met by a
  // closure of the recognised words, aligned, within 80 ms.
  const std::vector<VisemeKey> said = visemeTrack(truth), heard = visemeTrack(found);
  int closures = 0, met = 0;
  for (const VisemeKey& k : said) {
    if (!closed(k.viseme)) continue;
    ++closures;
    bool near = false;
    for (const VisemeKey& h : heard) near = near || (closed(h.viseme) && std::abs(h.seconds - k.seconds) <= 0.08);
    met += near;
  }
  std::printf("lip closures met: %d of %d\n", met, closures);
  EXPECT_GE(closures, 6);
  EXPECT_GE(met * 10, closures * 7);
  // Silence where the recording is silent, sound where it speaks.
  EXPECT_GE(speechAgreement(truth, found), 0.8);
  fs::remove_all(wav.parent_path());
}

TEST(Recognition, OtherLanguagesFollowTheLoudness) {
  const Speech truth = synthesize("Guten Morgen. Wie geht es Ihnen heute?", {"de", 175});
  const fs::path wav = scratch("de.wav");
  writeWav(wav, MonoAudio{truth.samples, truth.sampleRate});
  std::string note;
  RecordingOptions options;
  options.voice.voice = "de";
  options.note = [&](const std::string& n) { note = n; };
  const Speech found = speechFromRecording(wav, "", options);
  EXPECT_NE(note.find("the mouth follows the sound's loudness"), std::string::npos) << note;
  EXPECT_GE(speechAgreement(truth, found), 0.8);
  fs::remove_all(wav.parent_path());
}

TEST(Recognition, RefusesEmptySound) {
  std::string message;
  EXPECT_EQ(errorKindOf([] { recognizeWords({}); }, &message), ErrorKind::InvalidInput);
  EXPECT_EQ(errorKindOf([] { phonemesFromLoudness({}, 22050); }, &message), ErrorKind::InvalidInput);
}

// A long recording is cut at its pauses into utterances of 4-30 s, and where
// it has no pause for 30 s, at its quietest frame within the last 10 s.
TEST(Recognition, CutsARecordingAtItsPausesIntoUtterancesOfFourToThirtySeconds) {
  constexpr int kRate = 16000;
  std::vector<int16_t> bursts;  // 20 x (3 s of sound, 0.5 s of silence)
  for (int b = 0; b < 20; ++b) {
    for (int i = 0; i < 3 * kRate; ++i) bursts.push_back(int16_t(8000.0 * std::sin(0.2 * i)));
    bursts.insert(bursts.end(), size_t(kRate / 2), int16_t(0));
  }
  const std::vector<size_t> cuts = utteranceCuts(bursts);
  ASSERT_FALSE(cuts.empty());
  size_t previous = 0;
  for (size_t c : cuts) {
    const size_t inBurst = c % size_t(3.5 * kRate);
    EXPECT_GE(inBurst, size_t(3 * kRate)) << "a cut at " << c << " is not in a pause";
    EXPECT_GE(c - previous, size_t(4 * kRate));
    EXPECT_LE(c - previous, size_t(30 * kRate));
    previous = c;
  }
  EXPECT_LE(bursts.size() - previous, size_t(30 * kRate));

  std::vector<int16_t> hum(size_t(50 * kRate));  // no pause: one quieter moment at 25 s
  for (size_t i = 0; i < hum.size(); ++i) {
    const double level = std::abs(double(i) / kRate - 25.0) < 0.05 ? 900.0 : 9000.0;
    hum[i] = int16_t(level * std::sin(0.2 * double(i)));
  }
  const std::vector<size_t> forced = utteranceCuts(hum);
  ASSERT_EQ(forced.size(), 1u);
  EXPECT_NEAR(double(forced[0]) / kRate, 25.0, 0.06);
}

// Two lines with a pause between them go to two decoders at once; the words
// of both come back in order.
TEST(Recognition, RecognisesEachUtteranceOfALongerRecordingInOrder) {
  const Speech first = synthesize("The museum opens at nine and closes at five in the evening.", {"flite:rms", 175});
  const Speech second = synthesize(kLine, {"flite:rms", 175});
  std::vector<int16_t> both = first.samples;
  both.insert(both.end(), size_t(first.sampleRate), int16_t(0));
  both.insert(both.end(), second.samples.begin(), second.samples.end());
  const MonoAudio at16k = resampled(MonoAudio{both, first.sampleRate}, 16000);
  ASSERT_EQ(utteranceCuts(at16k.samples).size(), 1u);
  std::vector<double> progress;
  const std::string words = recognizeWords(at16k.samples, [&](double f) { progress.push_back(f); });
  std::printf("heard: %s\n", words.c_str());
  ASSERT_EQ(progress.size(), 2u);
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);
  const size_t museum = words.find("museum"), window = words.find("window");
  ASSERT_NE(museum, std::string::npos);
  ASSERT_NE(window, std::string::npos);
  EXPECT_LT(museum, window);
  EXPECT_NE(words.find("evening"), std::string::npos);
  EXPECT_NE(words.find("boxes"), std::string::npos);
}
