#include "speech/internal/flite_synthesis.h"

#include "core/error.h"

extern "C" {
#include <flite/flite.h>
cst_voice* register_cmu_us_slt(const char* voxdir);
cst_voice* register_cmu_us_rms(const char* voxdir);
cst_voice* register_cmu_us_awb(const char* voxdir);
cst_voice* register_cmu_us_kal16(const char* voxdir);
}

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <map>
#include <mutex>

namespace facestyler {

namespace {

struct FliteVoice {
  const char* name;
  const char* description;
  cst_voice* (*load)(const char*);
};

constexpr FliteVoice kVoices[] = {
    {"slt", "US English, female (CMU Arctic SLT, clustergen)", register_cmu_us_slt},
    {"rms", "US English, male (CMU Arctic RMS, clustergen)", register_cmu_us_rms},
    {"awb", "Scottish English, male (CMU Arctic AWB, clustergen)", register_cmu_us_awb},
    {"kal16", "US English, male (diphone, 16 kHz)", register_cmu_us_kal16},
};

std::mutex& fliteMutex() {
  static std::mutex m;
  return m;
}

// Flite's US English phone set (CMU, lower case) in IPA; "pau" is a pause.
std::string ipaOf(const std::string& phone) {
  static const std::map<std::string, std::string> table = {
      {"pau", ""},  {"aa", "ɑ"}, {"ae", "æ"},  {"ah", "ʌ"}, {"ao", "ɔ"}, {"aw", "aʊ"}, {"ax", "ə"},
      {"ay", "aɪ"}, {"b", "b"},  {"ch", "tʃ"}, {"d", "d"},  {"dh", "ð"}, {"eh", "ɛ"},  {"er", "ɝ"},
      {"ey", "eɪ"}, {"f", "f"},  {"g", "ɡ"},   {"hh", "h"}, {"ih", "ɪ"}, {"iy", "i"},  {"jh", "dʒ"},
      {"k", "k"},   {"l", "l"},  {"m", "m"},   {"n", "n"},  {"ng", "ŋ"}, {"ow", "oʊ"}, {"oy", "ɔɪ"},
      {"p", "p"},   {"r", "ɹ"},  {"s", "s"},   {"sh", "ʃ"}, {"t", "t"},  {"th", "θ"},  {"uh", "ʊ"},
      {"uw", "u"},  {"v", "v"},  {"w", "w"},   {"y", "j"},  {"z", "z"},  {"zh", "ʒ"},
  };
  const auto it = table.find(phone);
  return it == table.end() ? phone : it->second;  // an unknown phone keeps its name: the viseme table flags it
}

cst_voice* voiceNamed(const std::string& name) {
  static const bool initialised = (flite_init(), true);
  (void)initialised;
  static std::map<std::string, cst_voice*> loaded;
  if (const auto it = loaded.find(name); it != loaded.end()) return it->second;
  for (const FliteVoice& v : kVoices)
    if (name == v.name) {
      cst_voice* voice = v.load(nullptr);
      if (!voice) throw Error(ErrorKind::MissingFeature, std::string("flite voice '") + v.name + "' did not load");
      return loaded[name] = voice;
    }
  std::string all;
  for (const FliteVoice& v : kVoices) all += std::string(all.empty() ? "" : ", ") + "flite:" + v.name;
  throw Error(ErrorKind::InvalidInput, "unknown voice 'flite:" + name + "' (Flite's voices: " + all + ")");
}

}  // namespace

std::vector<VoiceInfo> fliteVoices() {
  std::vector<VoiceInfo> out;
  for (const FliteVoice& v : kVoices) out.push_back({std::string("flite:") + v.name, "flite", "en-us", v.description});
  return out;
}

Speech synthesizeWithFlite(std::string_view text, const std::string& voiceName, int rate) {
  std::lock_guard lock(fliteMutex());
  cst_voice* voice = voiceNamed(voiceName);
  flite_feat_set_float(voice->features, "duration_stretch", 175.0f / float(rate));
  const std::string zeroTerminated(text);
  cst_utterance* utt = flite_synth_text(zeroTerminated.c_str(), voice);
  if (!utt) throw Error(ErrorKind::InvalidInput, "flite could not synthesise the text");
  Speech speech;
  const cst_wave* wave = utt_wave(utt);
  if (wave && wave->num_samples > 0 && wave->samples) {
    speech.sampleRate = wave->sample_rate;
    const int channels = std::max(1, wave->num_channels);
    for (int i = 0; i < wave->num_samples; ++i) speech.samples.push_back(wave->samples[size_t(i) * size_t(channels)]);
  }
  double start = 0.0;
  for (cst_item* s = relation_head(utt_relation(utt, "Segment")); s; s = item_next(s)) {
    const std::string name = item_feat_string(s, "name");
    speech.phonemes.push_back({ipaOf(name), std::llround(start * speech.sampleRate)});
    start = item_feat_float(s, "end");
  }
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  size_t searched = 0;  // the words' names found in the text in order: where each begins
  for (cst_item* w = relation_head(utt_relation(utt, "Word")); w; w = item_next(w)) {
    const cst_item* first = flite_path_to_item(w, "R:SylStructure.daughter1.daughter1.R:Segment");
    if (!first) continue;
    const cst_item* before = item_prev(first);
    const double at = before ? item_feat_float(before, "end") : 0.0;
    speech.wordStarts.push_back(std::llround(at * speech.sampleRate));
    const size_t found = lower.find(item_feat_string(w, "name"), searched);
    speech.wordOffsets.push_back(found == std::string::npos ? -1 : int(found));
    if (found != std::string::npos) searched = found + 1;
  }
  delete_utterance(utt);
  speech.text = text;
  if (speech.samples.empty())
    throw Error(ErrorKind::InvalidInput, "nothing to say: flite produced no sound for the text");
  const auto last = int64_t(speech.samples.size());
  for (TimedPhoneme& p : speech.phonemes) p.sample = std::clamp<int64_t>(p.sample, 0, last);
  for (int64_t& w : speech.wordStarts) w = std::clamp<int64_t>(w, 0, last);
  return speech;
}

}  // namespace facestyler
