// Lip sync to a recording without its transcript. English: speech
// recognition with CMU PocketSphinx (Debian's pocketsphinx, with the US
// English acoustic model, language model and dictionary of
// pocketsphinx-en-us) gives the words, which are then aligned to the
// recording as a transcript would be. Other languages: the sound's loudness
// and brightness alone, as Rhubarb Lip Sync's phonetic mode does: silence
// closes the mouth, loud voiced frames open it, bright (fricative) frames
// narrow it.
#pragma once

#include "speech/synthesis.h"

#include <cstdint>
#include <string>
#include <vector>

namespace facestyler {

// `samples` mono at 16 kHz (what the acoustic model takes). Returns the words
// heard, lower case, separated by spaces ("" when none). Throws
// Error(MissingFeature) when the model is not installed.
std::string recognizeWords(const std::vector<int16_t>& samples16k);

// The loudness-driven stand-in: mono samples at any rate, phonemes every
// 40 ms or less ("" silent, "a" loud voiced, "e" quieter, "s" bright).
Speech phonemesFromLoudness(const std::vector<int16_t>& samples, int sampleRate);

}  // namespace facestyler
