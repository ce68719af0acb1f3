// Lip sync to a recording in a language with no recogniser here: the sound's
// loudness and brightness alone, as Rhubarb Lip Sync's phonetic mode does:
// silence closes the mouth, loud voiced frames open it, bright (fricative)
// frames narrow it.
#pragma once

#include "speech/synthesis.h"

#include <cstdint>
#include <vector>

namespace facestyler {

// Mono samples at any rate: phonemes every 40 ms or less ("" silent, "a" loud
// voiced, "e" quieter, "s" bright), and the samples.
Speech phonemesFromLoudness(const std::vector<int16_t>& samples, int sampleRate);

}  // namespace facestyler
