#include "speech/recorded_speech.h"

#include "media/audio_decode.h"
#include "speech/internal/loudness_speech.h"
#include "speech/internal/word_recognition.h"

#include <cmath>
#include <cstdio>

namespace facestyler {

namespace {

constexpr int kRate = 22050;

bool english(const std::string& voice) { return voice.rfind("en", 0) == 0 || voice.rfind("flite:", 0) == 0; }

}  // namespace

Speech speechFromRecording(const std::filesystem::path& path, const std::string& transcript,
                           const RecordingOptions& options) {
  const auto note = [&](const std::string& n) {
    if (options.note) options.note(n);
  };
  std::string text = transcript;
  const SpeechOptions& voice = options.voice;
  MonoAudio sound = decodeAudioFile(path, kRate);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    if (!english(voice.voice)) {
      note(path.string() + ": no transcript, and '" + voice.voice +
           "' is not English: the mouth follows the sound's loudness");
      return phonemesFromLoudness(sound.samples, kRate);
    }
    text = recognizeWords(resampled(sound, 16000).samples, options.recognize);
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
      note(path.string() + ": no transcript, and no words recognised: the mouth follows the sound's loudness");
      return phonemesFromLoudness(sound.samples, kRate);
    }
    const std::string quoted = text.size() > 80 ? text.substr(0, 77) + "..." : text;
    note(path.string() + ": no transcript: recognised as \"" + quoted + "\" (PocketSphinx, US English)");
  }
  Speech synthetic = synthesize(text, voice);
  if (synthetic.sampleRate != kRate) sound = resampled(sound, synthetic.sampleRate);
  AlignmentQuality quality;
  Speech aligned = alignToRecording(synthetic, std::move(sound.samples), options.align, &quality);
  if (options.quality) *options.quality = quality;
  if (!quality.confident) {
    char match[96];
    std::snprintf(match, sizeof match, "%.0f%% diagonal, mean distance %.1f", quality.diagonal * 100.0,
                  quality.meanCost);
    note(path.string() + ": low confidence: the recording does not seem to say the transcript (its match: " + match +
         "); the mouth may not follow it");
  }
  return aligned;
}

}  // namespace facestyler
