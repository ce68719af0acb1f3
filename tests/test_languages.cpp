// Lip shapes in ten languages beyond English: for each, a sentence with
// bilabials, labiodentals and rounded vowels, spoken by espeak-ng; every such
// phoneme must become its viseme (1, 2, 13 or 14) at its own time, and no
// phoneme may fall outside the viseme table.
#include "speech/phoneme_visemes.h"
#include "speech/speech_animation.h"
#include "speech/synthesis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>

using namespace facestyler;

namespace {

struct Language {
  const char* voice;
  const char* sentence;
};

constexpr Language kLanguages[] = {
    {"de", "Vier Bären sahen über das Wasser, und Mutter Uhu flog fort."},
    {"fr", "Le beau poisson vole au-dessus du mur, pour voir la ville."},
    {"es", "Mi buen amigo fue a vivir a Bolivia con un oso."},
    {"it", "Il mio bel fiore vive sotto un muro nuovo."},
    {"pt", "O meu bom amigo foi viver no Porto com a mulher."},
    {"nl", "Mijn vader fietst over de brug, maar de boot vaart voorbij."},
    {"fi", "Pieni poika ui, vanha mummo nukkuu, ja fysiikka on hauskaa."},
    {"pl", "Mój brat pije wodę, a mama mówi o filmie."},
    {"ru", "Мама мыла раму, а Вова пошёл в поле за футболом."},
    // Mandarin as pinyin: Debian 12's espeak-ng reads Hanzi through its "cmn"
    // voice as pinyin whose tone digits it speaks as English numbers.
    {"cmn-latn-pinyin", "ma1 ma1 ma4 ma3, ba4 ba5 bu4 pa4, fei1 ji1 fei1 guo4 wu3 han4, wo3 men2 qu4 po1 shang4."},
};

// The first sound of an IPA phoneme, skipping stress and length marks, as UTF-8.
std::string firstSound(const std::string& ipa) {
  size_t i = 0;
  while (i < ipa.size()) {
    const auto c = static_cast<unsigned char>(ipa[i]);
    const size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : 4;
    std::string cp = ipa.substr(i, len);
    i += len;
    if (cp == "ˈ" || cp == "ˌ" || cp == "ː" || cp == "-" || cp == "'" || cp == "," || cp == ":" || cp == "_") continue;
    return cp;
  }
  return "";
}

// The mouth each sound class must make, by an IPA table of its own (not the engine's).
int expectedViseme(const std::string& sound, const std::string& ipa) {
  static const std::set<std::string> bilabial{"p", "b", "m", "ɸ", "β"};
  static const std::set<std::string> labiodental{"f", "v", "ɱ", "ʋ"};
  static const std::set<std::string> roundedMid{"o", "ɔ", "ø", "œ", "ɒ", "ɵ"};
  static const std::set<std::string> roundedClose{"u", "ʊ", "y", "ʏ", "ʉ"};
  if (bilabial.count(sound)) return 1;
  if (labiodental.count(sound)) return ipa.rfind("pf", 0) == 0 ? 1 : 2;
  if (roundedMid.count(sound)) return 13;
  if (roundedClose.count(sound)) return 14;
  return -1;  // not one of the classes checked here
}

}  // namespace

TEST(Languages, BilabialsLabiodentalsAndRoundedVowelsMakeTheirShapesOnTime) {
  for (const Language& language : kLanguages) {
    SCOPED_TRACE(language.voice);
    const Speech speech = synthesize(language.sentence, {language.voice, 175});
    const std::vector<VisemeKey> track = visemeTrack(speech);
    std::map<int, int> checked;  // viseme class -> phonemes checked
    std::map<std::string, int> unknown;
    std::string sequence;
    for (const TimedPhoneme& p : speech.phonemes) sequence += p.ipa + " ";
    for (size_t index = 0; index < speech.phonemes.size(); ++index) {
      const TimedPhoneme& p = speech.phonemes[index];
      if (!lookUpViseme(p.ipa).known) unknown[p.ipa]++;
      const std::string sound = firstSound(p.ipa);
      const int want = expectedViseme(sound, p.ipa);
      if (want < 0) continue;
      const double t = double(p.sample) / speech.sampleRate;
      // The key in force where the phoneme starts: its shape, set at or before it.
      const VisemeKey* active = nullptr;
      for (const VisemeKey& k : track)
        if (k.seconds <= t + 1e-6) active = &k;
      ASSERT_NE(active, nullptr) << p.ipa << " at " << t << " s";
      EXPECT_EQ(active->viseme, want) << "'" << p.ipa << "' at " << t << " s in: " << sequence;
      // Set at this phoneme's own onset, unless the sound before it already had that shape
      // (glottals, which take the next shape, in between).
      int before = 0;
      for (size_t q = index; q-- > 0;)
        if (const int v = visemeForPhoneme(speech.phonemes[q].ipa); v != -1) {
          before = v;
          break;
        }
      const bool carried = before == want && active->seconds < t;
      const bool ownOnset = std::abs(active->seconds - t) < 1e-3 ||
                            (index > 0 && visemeForPhoneme(speech.phonemes[index - 1].ipa) == -1 &&
                             active->seconds >= double(speech.phonemes[index - 1].sample) / speech.sampleRate - 1e-3);
      EXPECT_TRUE(carried || ownOnset) << "'" << p.ipa << "' at " << t << " s shows a key set at " << active->seconds;
      checked[want == 14 ? 13 : want]++;
    }
    std::string unknownList;
    for (const auto& [ipa, n] : unknown) unknownList += "'" + ipa + "' x" + std::to_string(n) + " ";
    EXPECT_TRUE(unknown.empty()) << "not in the viseme table: " << unknownList << "in: " << sequence;
    EXPECT_GE(checked[1], 2) << "bilabials in: " << sequence;
    EXPECT_GE(checked[2], 1) << "labiodentals in: " << sequence;
    EXPECT_GE(checked[13], 2) << "rounded vowels in: " << sequence;
  }
}

TEST(Languages, ALanguageSwitchIsNoSound) {
  const Speech hanzi = synthesize("妈妈骂马", {"cmn", 175});
  bool switched = false;
  for (const TimedPhoneme& p : hanzi.phonemes)
    if (p.ipa.rfind('(', 0) == 0) {
      switched = true;
      EXPECT_EQ(lookUpViseme(p.ipa).viseme, 0) << p.ipa;
      EXPECT_TRUE(lookUpViseme(p.ipa).known) << p.ipa;
    }
  EXPECT_TRUE(switched) << "espeak-ng no longer switches to English for the tone digits; drop the pinyin workaround";
}

TEST(Languages, ASoundTheTableDoesNotKnowIsFlaggedNotDropped) {
  const VisemeMatch click = lookUpViseme("ʘ");  // a bilabial click: in no viseme class
  EXPECT_FALSE(click.known);
  EXPECT_EQ(click.viseme, 11);
  EXPECT_TRUE(lookUpViseme("ˈo").known);
  EXPECT_EQ(lookUpViseme("ˈo").viseme, 13);
  EXPECT_EQ(lookUpViseme("").viseme, 0);
}
