// Forced alignment: a transcript's phonemes placed on a recording of it
// (speech/forced_alignment.h), and recordings decoded (media/audio_decode.h).
// The "recording" is espeak-ng speaking the text in another voice, at another
// rate, with noise: its own phoneme events are the truth the alignment is
// checked against.
#include "core/error.h"
#include "expect_error.h"
#include "media/audio_decode.h"
#include "media/video_writer.h"
#include "speech/forced_alignment.h"
#include "speech/synthesis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <unistd.h>

using namespace facestyler;
namespace fs = std::filesystem;

namespace {

constexpr const char* kText =
    "The photographs of a person are projected onto a generic head. Each view is weighted by how directly it faces "
    "the surface, and the colours are blended into one map. Then the head is unrolled onto a cylinder.";

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("facestyler_align_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

struct Errors {
  double median = 0, p90 = 0, max = 0;
};

// The first word is left out: espeak-ng reports it at sample 0, in the leading silence.
Errors errorsOf(const std::vector<int64_t>& got, const std::vector<int64_t>& truth, int rate) {
  std::vector<double> e;
  for (size_t i = 1; i < got.size() && i < truth.size(); ++i) e.push_back(std::abs(double(got[i] - truth[i])) / rate);
  std::sort(e.begin(), e.end());
  return {e[e.size() / 2], e[e.size() * 9 / 10], e.back()};
}

void expectError(const std::function<void()>& f, ErrorKind kind, const std::string& message) {
  std::string got;
  EXPECT_EQ(errorKindOf(f, &got), kind) << got;
  EXPECT_EQ(got, message);
}

}  // namespace

TEST(ForcedAlignment, PlacesTheWordsOnAnotherVoicesSlowerNoisyRecording) {
  const Speech transcript = synthesize(kText);
  Speech recording = synthesize(kText, SpeechOptions{"en+f3", 135});
  ASSERT_EQ(recording.wordStarts.size(), transcript.wordStarts.size());
  // A speaker's own pauses: 0.4 s before the first word, 0.7 s more before the
  // second sentence.
  const int rate = recording.sampleRate;
  const auto pause = [&](size_t at, double seconds) {
    const int64_t n = int64_t(seconds * rate);
    recording.samples.insert(recording.samples.begin() + int64_t(at), size_t(n), int16_t(0));
    for (int64_t& w : recording.wordStarts)
      if (w >= int64_t(at)) w += n;
  };
  // Inside the silence between the sentences: the middle of the longest quiet run there.
  size_t best = 0, bestLength = 0;
  for (size_t i = size_t(recording.wordStarts[8]), run = 0; i < size_t(recording.wordStarts[12]); ++i) {
    run = std::abs(recording.samples[i]) < 100 ? run + 1 : 0;
    if (run > bestLength) bestLength = run, best = i - run / 2;
  }
  ASSERT_GT(bestLength, size_t(rate / 20)) << "no pause between the sentences";
  pause(best, 0.7);
  pause(0, 0.4);
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, 300.0f);  // about -40 dB under full scale
  for (int16_t& s : recording.samples) s = int16_t(std::clamp(float(s) + noise(rng), -32768.0f, 32767.0f));

  const Speech aligned = alignToRecording(transcript, recording.samples);
  ASSERT_EQ(aligned.samples.size(), recording.samples.size());
  ASSERT_EQ(aligned.wordStarts.size(), recording.wordStarts.size());
  const Errors e = errorsOf(aligned.wordStarts, recording.wordStarts, recording.sampleRate);
  // Stretching the transcript's timing in proportion, the baseline the match must beat.
  std::vector<int64_t> stretched;
  for (int64_t s : transcript.wordStarts)
    stretched.push_back(int64_t(double(s) * double(recording.samples.size()) / double(transcript.samples.size())));
  const Errors base = errorsOf(stretched, recording.wordStarts, recording.sampleRate);
  std::printf("word starts: median %.3f s, p90 %.3f s, max %.3f s (proportional: %.3f, %.3f, %.3f)\n", e.median, e.p90,
              e.max, base.median, base.p90, base.max);
  EXPECT_LE(e.median, 0.040);
  EXPECT_LE(e.p90, 0.080);
  EXPECT_LE(e.max, 0.100);
  EXPECT_LT(e.p90, base.p90 / 4);
  for (size_t k = 1; k < aligned.phonemes.size(); ++k)
    EXPECT_GE(aligned.phonemes[k].sample, aligned.phonemes[k - 1].sample);
}

// Three and a half minutes with a speaker's 20 s silence in the middle (a
// match kept near proportional timing cannot cross it): coarse to fine, the
// words still land, in a step table that grows with the length, not its square.
TEST(ForcedAlignment, AlignsALongRecordingAcrossALongPauseInLinearMemory) {
  std::string text;
  for (int k = 0; k < 12; ++k) text += std::string(kText) + " ";
  const Speech transcript = synthesize(text);
  Speech recording = synthesize(text, SpeechOptions{"en+f3", 135});
  ASSERT_EQ(recording.wordStarts.size(), transcript.wordStarts.size());
  const size_t middle = recording.wordStarts.size() / 2;
  const int64_t at = recording.wordStarts[middle], n = int64_t(20.0 * recording.sampleRate);
  recording.samples.insert(recording.samples.begin() + at, size_t(n), int16_t(0));
  for (size_t w = middle; w < recording.wordStarts.size(); ++w) recording.wordStarts[w] += n;
  std::mt19937 rng(11);
  std::normal_distribution<float> noise(0.0f, 300.0f);
  for (int16_t& s : recording.samples) s = int16_t(std::clamp(float(s) + noise(rng), -32768.0f, 32767.0f));

  std::vector<double> reported;
  AlignmentOptions options;
  options.progress = [&](double f) { reported.push_back(f); };
  AlignmentQuality quality;
  const Speech aligned = alignToRecording(transcript, recording.samples, options, &quality);
  ASSERT_EQ(aligned.wordStarts.size(), recording.wordStarts.size());
  const Errors e = errorsOf(aligned.wordStarts, recording.wordStarts, recording.sampleRate);
  const double frames = recording.seconds() * 100.0;
  std::printf("%.0f s: word starts median %.3f s, p90 %.3f s, max %.3f s; step table %.0f bytes a frame; %s\n",
              recording.seconds(), e.median, e.p90, e.max, double(quality.tableBytes) / frames,
              quality.confident ? "confident" : "low confidence");
  EXPECT_LE(e.median, 0.040);
  EXPECT_LE(e.p90, 0.080);
  EXPECT_LE(e.max, 0.200);
  EXPECT_TRUE(quality.confident);
  EXPECT_LE(double(quality.tableBytes), 150.0 * frames);
  ASSERT_FALSE(reported.empty());
  EXPECT_TRUE(std::is_sorted(reported.begin(), reported.end()));
  EXPECT_DOUBLE_EQ(reported.back(), 1.0);
}

TEST(AudioDecode, ReadsAWavExactlyAndResamplesIt) {
  const Speech s = synthesize("Hello there.");
  const fs::path wav = scratch("hello.wav");
  writeWav(wav, MonoAudio{s.samples, s.sampleRate});
  const MonoAudio same = decodeAudioFile(wav, s.sampleRate);
  EXPECT_EQ(same.sampleRate, s.sampleRate);
  EXPECT_EQ(same.samples, s.samples);
  const MonoAudio down = decodeAudioFile(wav, 16000);
  EXPECT_EQ(down.sampleRate, 16000);
  EXPECT_NEAR(double(down.samples.size()) / 16000.0, s.seconds(), 0.01);
  fs::remove_all(wav.parent_path());
}

TEST(AudioDecode, NamesTheFileAndWhatIsWrong) {
  const fs::path missing = scratch("missing.wav");
  expectError([&] { decodeAudioFile(missing, 22050); }, ErrorKind::Io, missing.string() + ": no such file");
  const fs::path text = scratch("words.mp3");
  std::ofstream(text) << "these are words, not sound\n";
  try {
    decodeAudioFile(text, 22050);
    ADD_FAILURE() << "a text file decoded as sound";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(text.string() + ": ", 0), 0u) << e.what();
  }
  const Speech s = synthesize("Hello there, this is long enough.");
  const fs::path wav = scratch("long.wav");
  writeWav(wav, MonoAudio{s.samples, s.sampleRate});
  expectError([&] { decodeAudioFile(wav, 22050, 0.5); }, ErrorKind::Limit,
              wav.string() + ": is longer than 0 s of sound");
  // An AU header claiming 687,873,856 samples a second (the resampler would
  // build its filter for minutes), and a playlist that would open other files.
  const fs::path au = scratch("fast.au");
  {
    std::ofstream out(au, std::ios::binary);
    const unsigned char header[24] = {'.', 's', 'n', 'd', 0,    0, 0,    24,   0, 0, 0x06, 0x40,
                                      0,   0,   0,   3,   0x29, 0, 0x1f, 0x40, 0, 0, 0,    1};
    out.write(reinterpret_cast<const char*>(header), sizeof header);
    for (int i = 0; i < 800; ++i) out.put(char(i * 7));
  }
  expectError([&] { decodeAudioFile(au, 16000); }, ErrorKind::Format,
              au.string() + ": its sound's sample rate (687873856 Hz) is outside 1000-768000 Hz");
  const fs::path list = scratch("list.ffconcat");
  std::ofstream(list) << "ffconcat version 1.0\nfile '" << wav.string() << "'\n";
  expectError([&] { decodeAudioFile(list, 16000); }, ErrorKind::Format,
              list.string() +
                  ": is not a sound file read here (WAV, MP3, Ogg, FLAC, MP4/M4A, Matroska/WebM, AAC, "
                  "AIFF, ...)");
  fs::remove_all(wav.parent_path());
}

TEST(ForcedAlignment, RefusesWhatCannotBeAligned) {
  const Speech transcript = synthesize("Hello there.");
  expectError([&] { alignToRecording(transcript, {}); }, ErrorKind::InvalidInput, "the recording holds no sound");
}

TEST(ForcedAlignment, SaysWhenTheRecordingDoesNotSpeakTheTranscript) {
  const Speech transcript = synthesize(kText);
  AlignmentQuality same, otherVoice, otherEngine, otherText, noise;
  alignToRecording(transcript, synthesize(kText, SpeechOptions{"en+f3", 135}).samples, {}, &otherVoice);
  alignToRecording(transcript, synthesize(kText, SpeechOptions{"en", 175}).samples, {}, &same);
  const Speech flite = synthesize(kText, SpeechOptions{"flite:rms", 175});
  const fs::path wav = scratch("flite.wav");
  writeWav(wav, MonoAudio{flite.samples, flite.sampleRate});
  AlignmentQuality otherEngineFlite;
  alignToRecording(transcript, decodeAudioFile(wav, transcript.sampleRate).samples, {}, &otherEngineFlite);
  fs::remove_all(wav.parent_path());
  alignToRecording(transcript, synthesize(kText, SpeechOptions{"en-us", 200}).samples, {}, &otherEngine);
  alignToRecording(transcript,
                   synthesize("Bright yellow taxis queue outside the railway station every single morning, honking.",
                              SpeechOptions{"en+m3", 160})
                       .samples,
                   {}, &otherText);
  std::mt19937 rng(3);
  std::normal_distribution<float> white(0.0f, 3000.0f);
  std::vector<int16_t> hiss(transcript.samples.size());
  for (int16_t& s : hiss) s = int16_t(std::clamp(white(rng), -32768.0f, 32767.0f));
  alignToRecording(transcript, hiss, {}, &noise);
  for (const auto& [name, q] :
       {std::pair{"same", same}, std::pair{"other voice", otherVoice}, std::pair{"en-us", otherEngine},
        std::pair{"other text", otherText}, std::pair{"noise", noise}, std::pair{"flite:rms", otherEngineFlite}})
    std::printf("%s: mean cost %.2f, diagonal %.2f\n", name, q.meanCost, q.diagonal);
  EXPECT_TRUE(otherEngineFlite.confident);
  EXPECT_TRUE(same.confident);
  EXPECT_TRUE(otherVoice.confident);
  EXPECT_TRUE(otherEngine.confident);
  EXPECT_FALSE(otherText.confident);
  EXPECT_FALSE(noise.confident);
}
