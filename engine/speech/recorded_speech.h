// A recording as a Speech (its sound, its phonemes in time), the one entry
// for `say --audio` and `facestyler-viewer --audio`:
//   - with a transcript: forced alignment (speech/forced_alignment.h);
//   - without, in English: word recognition (speech/word_recognition.h), then alignment;
//   - without, in another language: the sound's loudness (speech/loudness_speech.h).
#pragma once

#include "speech/forced_alignment.h"
#include "speech/synthesis.h"

#include <filesystem>
#include <functional>
#include <string>

namespace facestyler {

struct RecordingOptions {
  SpeechOptions voice;                           // the transcript's voice; its language picks recognition or loudness
  AlignmentOptions align;                        // progress while matching
  std::function<void(double)> recognize;         // progress while recognising words (no transcript)
  std::function<void(const std::string&)> note;  // how the phonemes were found, low confidence
  AlignmentQuality* quality = nullptr;           // if given, the match's, where there was one
};

// Decodes `path` (any format FFmpeg reads) and places phonemes on it. The
// Speech's samples are the recording's, at espeak-ng's rate (22,050 Hz).
Speech speechFromRecording(const std::filesystem::path& path, const std::string& transcript,
                           const RecordingOptions& options);

}  // namespace facestyler
