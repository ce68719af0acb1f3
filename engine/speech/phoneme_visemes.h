// Phonemes (IPA, as espeak-ng reports them) to the 14 MPEG-4 visemes of FAP 1,
// by the phoneme's first sound: place of articulation for consonants,
// height, backness and rounding for vowels. Language-independent.
#pragma once

#include <string_view>

namespace facestyler {

// The MPEG-4 viseme (0..14) for an IPA phoneme; 0 for a pause ("") or
// silence. Glottal sounds (h, ʔ) have no mouth shape of their own: -1, the
// caller takes the next phoneme's.
int visemeForPhoneme(std::string_view ipa);

struct VisemeMatch {
  int viseme = 0;     // as visemeForPhoneme
  bool known = true;  // false: a sound the table does not list, given a neutral, half-open mouth (11)
};
VisemeMatch lookUpViseme(std::string_view ipa);

}  // namespace facestyler
