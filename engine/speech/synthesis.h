// Text to speech with espeak-ng: the audio samples and, from espeak-ng's own
// phoneme events, when each phoneme starts in them. Phonemes are reported as
// IPA (one naming for every language espeak-ng speaks); a pause is "".
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace facestyler {

struct SpeechOptions {
  std::string voice = "en";  // an espeak-ng voice or language, or "flite:NAME" (listVoices())
  int rate = 175;            // words per minute, 80..450
};

struct TimedPhoneme {
  std::string ipa;     // "" = a pause
  int64_t sample = 0;  // where it starts in Speech::samples
};

struct Speech {
  std::vector<int16_t> samples;  // mono
  int sampleRate = 22050;
  std::vector<TimedPhoneme> phonemes;  // in order
  std::vector<int64_t> wordStarts;     // sample of each word's start
  std::vector<int> wordOffsets;        // beside each, the byte of `text` where that word begins (-1: unknown)
  std::string text;                    // what is said, where known (the synthesised or recognised text)
  double seconds() const { return sampleRate > 0 ? double(samples.size()) / sampleRate : 0.0; }
};

// Synthesises `text` (UTF-8). The voice picks the engine: "flite:NAME" is
// CMU Flite's voice NAME (speech/flite_synthesis.h), anything else an
// espeak-ng voice or language. Throws facestyler::Error on empty text, an
// unknown voice, a rate out of range, or the engine failing (its data
// missing). Each engine is one process-wide instance: calls are serialised.
Speech synthesize(std::string_view text, const SpeechOptions& options = {});

struct VoiceInfo {
  std::string name;      // what SpeechOptions::voice takes
  std::string engine;    // "espeak-ng" or "flite"
  std::string language;  // e.g. "de", "en-us"
  std::string description;
};

// Every voice of every engine: espeak-ng's (languages and variants' bases), then Flite's.
std::vector<VoiceInfo> listVoices();

}  // namespace facestyler
