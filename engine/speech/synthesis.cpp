#include "speech/synthesis.h"

#include "core/error.h"
#include "speech/internal/flite_synthesis.h"

#include <espeak-ng/speak_lib.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <mutex>

namespace facestyler {

namespace {

std::mutex& engineMutex() {
  static std::mutex m;
  return m;
}

// espeak-ng's sample rate once initialised (phoneme events as IPA), or the error.
int initialisedRate() {
  static const int rate =
      espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr,
                        espeakINITIALIZE_PHONEME_EVENTS | espeakINITIALIZE_PHONEME_IPA | espeakINITIALIZE_DONT_EXIT);
  if (rate <= 0) throw Error(ErrorKind::MissingFeature, "espeak-ng could not start (is espeak-ng-data installed?)");
  return rate;
}

int collect(short* wav, int count, espeak_EVENT* events) {
  if (!events) return 0;
  auto* speech = static_cast<Speech*>(events->user_data);
  if (!speech) return 0;
  if (wav && count > 0) speech->samples.insert(speech->samples.end(), wav, wav + count);
  for (espeak_EVENT* e = events; e->type != espeakEVENT_LIST_TERMINATED; ++e) {
    if (e->type == espeakEVENT_PHONEME) {
      const char* s = e->id.string;
      speech->phonemes.push_back({std::string(s, strnlen(s, sizeof e->id.string)), int64_t(e->sample)});
    } else if (e->type == espeakEVENT_WORD) {
      speech->wordStarts.push_back(int64_t(e->sample));
      speech->wordOffsets.push_back(e->text_position);  // a character (1-based) for now
    }
  }
  return 0;
}

}  // namespace

Speech synthesize(std::string_view text, const SpeechOptions& options) {
  if (std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isspace(c); }))
    throw Error(ErrorKind::InvalidInput, "nothing to say: the text is empty");
  if (text.find('\0') != std::string_view::npos)
    throw Error(ErrorKind::InvalidInput, "the text contains a NUL character");
  if (options.rate < espeakRATE_MINIMUM || options.rate > espeakRATE_MAXIMUM)
    throw Error(ErrorKind::InvalidInput, "speech rate " + std::to_string(options.rate) +
                                             " words per minute is outside " + std::to_string(espeakRATE_MINIMUM) +
                                             ".." + std::to_string(espeakRATE_MAXIMUM));
  if (options.voice.empty() || options.voice.size() > 64 ||
      !std::all_of(options.voice.begin(), options.voice.end(), [](unsigned char c) { return std::isgraph(c); }))
    throw Error(ErrorKind::InvalidInput, "voice '" + options.voice + "' is not a voice name");

  if (options.voice.rfind("flite:", 0) == 0) return synthesizeWithFlite(text, options.voice.substr(6), options.rate);

  std::lock_guard lock(engineMutex());
  Speech speech;
  speech.sampleRate = initialisedRate();
  espeak_SetSynthCallback(collect);
  if (espeak_SetVoiceByName(options.voice.c_str()) != EE_OK)
    throw Error(ErrorKind::InvalidInput,
                "unknown voice '" + options.voice + "' (neither an espeak-ng voice or language nor flite:NAME)");
  espeak_SetParameter(espeakRATE, options.rate, 0);
  const std::string zeroTerminated(text);
  const espeak_ERROR result = espeak_Synth(zeroTerminated.c_str(), zeroTerminated.size() + 1, 0, POS_CHARACTER, 0,
                                           espeakCHARS_UTF8, nullptr, &speech);
  if (result != EE_OK || espeak_Synchronize() != EE_OK)
    throw Error(ErrorKind::InvalidInput,
                "espeak-ng could not synthesise the text (error " + std::to_string(int(result)) + ")");
  if (speech.samples.empty())
    throw Error(ErrorKind::InvalidInput, "nothing to say: espeak-ng produced no sound for the text");
  // Events arrive in order; keep them inside the sound.
  const auto last = int64_t(speech.samples.size());
  for (TimedPhoneme& p : speech.phonemes) p.sample = std::clamp<int64_t>(p.sample, 0, last);
  std::vector<int> byteOfCharacter;  // UTF-8: the characters' first bytes
  for (size_t b = 0; b < text.size(); ++b)
    if ((static_cast<unsigned char>(text[b]) & 0xC0) != 0x80) byteOfCharacter.push_back(int(b));
  for (int& o : speech.wordOffsets)
    o = o >= 1 && size_t(o) <= byteOfCharacter.size() ? byteOfCharacter[size_t(o) - 1] : -1;
  speech.text = text;
  return speech;
}

std::vector<VoiceInfo> listVoices() {
  std::vector<VoiceInfo> out;
  {
    std::lock_guard lock(engineMutex());
    initialisedRate();
    for (const espeak_VOICE** v = espeak_ListVoices(nullptr); v && *v; ++v) {
      const char* languages = (*v)->languages;  // priority byte, then a name, repeated
      const std::string language = languages && *languages ? std::string(languages + 1) : "";
      if (!language.empty()) out.push_back({language, "espeak-ng", language, (*v)->name ? (*v)->name : ""});
    }
  }
  for (VoiceInfo& v : fliteVoices()) out.push_back(std::move(v));
  return out;
}

}  // namespace facestyler
