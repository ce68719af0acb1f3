// Lip sync to an English recording without its transcript: speech recognition
// with CMU PocketSphinx (Debian's pocketsphinx, with the US English acoustic
// model, language model and dictionary of pocketsphinx-en-us) gives the
// words, which are then aligned to the recording as a transcript would be
// (speech/recorded_speech.h).
//
// The recording is cut at its pauses into utterances of 4-30 s (one with no
// pause is cut at its quietest frame), which decoders, one a core (at most
// four), recognise in parallel: memory stays that of one utterance a decoder
// however long the recording, and the time is shared out.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace facestyler {

// Where the recording is cut: samples (16 kHz) at which each utterance after
// the first begins. For the tests.
std::vector<size_t> utteranceCuts(const std::vector<int16_t>& samples16k);

// `samples` mono at 16 kHz (what the acoustic model takes). Returns the words
// heard, lower case, separated by spaces ("" when none). `progress` (0..1)
// follows the utterances done. Throws Error(MissingFeature) when the model is
// not installed.
std::string recognizeWords(const std::vector<int16_t>& samples16k,
                           const std::function<void(double)>& progress = nullptr);

}  // namespace facestyler
