#include "speech/phoneme_visemes.h"

#include <cstdint>
#include <utility>

namespace facestyler {

namespace {

// The first code point of a UTF-8 string, skipping stress and length marks.
char32_t firstSound(std::string_view s, size_t& next) {
  size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    char32_t cp = 0;
    size_t len = 1;
    if (c < 0x80) cp = c;
    else if ((c >> 5) == 0x6 && i + 1 < s.size())
      cp = ((c & 0x1Fu) << 6) | (s[i + 1] & 0x3Fu), len = 2;
    else if ((c >> 4) == 0xE && i + 2 < s.size())
      cp = ((c & 0x0Fu) << 12) | ((s[i + 1] & 0x3Fu) << 6) | (s[i + 2] & 0x3Fu), len = 3;
    else if ((c >> 3) == 0x1E && i + 3 < s.size())
      cp = ((c & 0x07u) << 18) | ((s[i + 1] & 0x3Fu) << 12) | ((s[i + 2] & 0x3Fu) << 6) | (s[i + 3] & 0x3Fu), len = 4;
    i += len;
    if (cp == '(') {  // espeak-ng's language switch, "(en)": no sound
      const size_t close = s.find(')', i);
      i = close == std::string_view::npos ? s.size() : close + 1;
      continue;
    }
    // ˈ ˌ ː ˑ and espeak's own marks ("-", "'", ",", ":") are not sounds.
    if (cp == 0x2C8 || cp == 0x2CC || cp == 0x2D0 || cp == 0x2D1 || cp == '-' || cp == '\'' || cp == ',' || cp == ':' ||
        cp == '_')
      continue;
    next = i;
    return cp;
  }
  next = s.size();
  return 0;
}

constexpr std::pair<char32_t, int> kVisemes[] = {
    // 1 p, b, m: bilabials
    {'p', 1},
    {'b', 1},
    {'m', 1},
    {0x278, 1} /* ɸ */,
    {0x3B2, 1} /* β */,
    {0x299, 1} /* ʙ */,
    // 2 f, v: labiodentals
    {'f', 2},
    {'v', 2},
    {0x271, 2} /* ɱ */,
    {0x28B, 2} /* ʋ */,
    // 3 T, D: dentals
    {0x3B8, 3} /* θ */,
    {0xF0, 3} /* ð */,
    // 4 t, d: alveolar stops
    {'t', 4},
    {'d', 4},
    {0x288, 4} /* ʈ */,
    {0x256, 4} /* ɖ */,
    {'c', 4},
    {0x25F, 4} /* ɟ */,
    // 5 k, g: velars, uvulars
    {'k', 5},
    {'g', 5},
    {0x261, 5} /* ɡ */,
    {0x14B, 5} /* ŋ */,
    {'x', 5},
    {0x263, 5} /* ɣ */,
    {'q', 5},
    {0x3C7, 5} /* χ */,
    {0x262, 5} /* ɢ */,
    {0xE7, 5} /* ç */,
    // 6 tS, dZ, S: postalveolars
    {0x283, 6} /* ʃ */,
    {0x292, 6} /* ʒ */,
    {0x255, 6} /* ɕ */,
    {0x291, 6} /* ʑ */,
    {0x282, 6} /* ʂ */,
    {0x290, 6} /* ʐ */,
    // 7 s, z
    {'s', 7},
    {'z', 7},
    // 8 n, l: alveolar nasals and laterals
    {'n', 8},
    {'l', 8},
    {0x272, 8} /* ɲ */,
    {0x273, 8} /* ɳ */,
    {0x26B, 8} /* ɫ */,
    {0x26D, 8} /* ɭ */,
    {0x28E, 8} /* ʎ */,
    {0x26C, 8} /* ɬ */,
    {0x26E, 8} /* ɮ */,
    // 9 r: rhotics
    {'r', 9},
    {0x279, 9} /* ɹ */,
    {0x27E, 9} /* ɾ */,
    {0x27D, 9} /* ɽ */,
    {0x281, 9} /* ʁ */,
    {0x280, 9} /* ʀ */,
    {0x27B, 9} /* ɻ */,
    {0x25A, 9} /* ɚ */,
    {0x25D, 9} /* ɝ */,
    // 10 A: open vowels
    {'a', 10},
    {0x251, 10} /* ɑ */,
    {0xE6, 10} /* æ */,
    {0x28C, 10} /* ʌ */,
    {0x250, 10} /* ɐ */,
    {0x276, 10} /* ɶ */,
    // 11 e: mid front and central vowels
    {'e', 11},
    {0x25B, 11} /* ɛ */,
    {0x259, 11} /* ə */,
    {0x25C, 11} /* ɜ */,
    {0x258, 11} /* ɘ */,
    {0x25E, 11} /* ɞ */,
    // 12 I: close front vowels, palatal approximant
    {'i', 12},
    {0x26A, 12} /* ɪ */,
    {'j', 12},
    {0x2B2, 12} /* ʲ, palatalisation espeak-ng reports on its own (Polish, Russian) */,
    {0x268, 12} /* ɨ */,
    // 13 Q: rounded back and front-rounded mid vowels
    {'o', 13},
    {0x254, 13} /* ɔ */,
    {0x252, 13} /* ɒ */,
    {0xF8, 13} /* ø */,
    {0x153, 13} /* œ */,
    {0x264, 13} /* ɤ */,
    {0x275, 13} /* ɵ */,
    // 14 U: close rounded vowels, labial-velar approximants
    {'u', 14},
    {0x28A, 14} /* ʊ */,
    {'w', 14},
    {'y', 14},
    {0x28F, 14} /* ʏ */,
    {0x26F, 14} /* ɯ */,
    {0x289, 14} /* ʉ */,
    {0x265, 14} /* ɥ */,
    {0x270, 14} /* ɰ */,
};

}  // namespace

int visemeForPhoneme(std::string_view ipa) { return lookUpViseme(ipa).viseme; }

VisemeMatch lookUpViseme(std::string_view ipa) {
  size_t next = 0;
  const char32_t sound = firstSound(ipa, next);
  if (sound == 0) return {0, true};
  if (sound == 't' || sound == 'd') {  // affricates: tʃ dʒ take the fricative's shape, ts dz the sibilant's
    size_t after = 0;
    const char32_t second = firstSound(ipa.substr(next), after);
    if (second == 0x283 || second == 0x292 || second == 0x255 || second == 0x291 || second == 0x282 || second == 0x290)
      return {6, true};
    if (second == 's' || second == 'z') return {7, true};
  }
  if (sound == 'h' || sound == 0x294 /* ʔ */ || sound == 0x266 /* ɦ */) return {-1, true};
  for (const auto& [cp, viseme] : kVisemes)
    if (cp == sound) return {viseme, true};
  return {11, false};  // an unlisted sound: a neutral, half-open mouth
}

}  // namespace facestyler
