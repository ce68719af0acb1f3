#include "speech/phoneme_recognition.h"

#include "core/error.h"

#include <pocketsphinx.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <string>

namespace facestyler {

namespace {

constexpr const char* kModelDir = "/usr/share/pocketsphinx/model/en-us";

std::mutex& recognizerMutex() {
  static std::mutex m;
  return m;
}

struct Decoder {
  cmd_ln_t* config = nullptr;
  ps_decoder_t* ps = nullptr;
  Decoder() {
    const std::string hmm = std::string(kModelDir) + "/en-us";
    const std::string lm = std::string(kModelDir) + "/en-us.lm.bin";
    const std::string dict = std::string(kModelDir) + "/cmudict-en-us.dict";
    std::error_code ec;
    if (!std::filesystem::is_directory(hmm, ec) || !std::filesystem::is_regular_file(lm, ec) ||
        !std::filesystem::is_regular_file(dict, ec))
      throw Error(ErrorKind::MissingFeature, "speech recognition needs PocketSphinx's US English model (" + hmm + ", " +
                                                 lm + ", " + dict + "): install pocketsphinx-en-us");
    config = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", hmm.c_str(), "-lm", lm.c_str(), "-dict", dict.c_str(),
                         "-logfn", "/dev/null", nullptr);
    if (!config) throw Error(ErrorKind::MissingFeature, "PocketSphinx refused its configuration");
    ps = ps_init(config);
    if (!ps) {
      cmd_ln_free_r(config);
      throw Error(ErrorKind::MissingFeature, "PocketSphinx could not load its model from " + hmm);
    }
  }
  Decoder(const Decoder&) = delete;
  Decoder& operator=(const Decoder&) = delete;
  ~Decoder() {
    ps_free(ps);
    cmd_ln_free_r(config);
  }
};

}  // namespace

std::string recognizeWords(const std::vector<int16_t>& samples16k) {
  if (samples16k.empty()) throw Error(ErrorKind::InvalidInput, "the recording holds no sound");
  std::lock_guard lock(recognizerMutex());
  static Decoder decoder;  // loaded once: a few hundred milliseconds
  if (ps_start_utt(decoder.ps) < 0) throw Error(ErrorKind::InvalidInput, "PocketSphinx could not start");
  constexpr size_t kChunk = 16000;
  for (size_t at = 0; at < samples16k.size(); at += kChunk) {
    const size_t n = std::min(kChunk, samples16k.size() - at);
    if (ps_process_raw(decoder.ps, samples16k.data() + at, n, FALSE, FALSE) < 0)
      throw Error(ErrorKind::InvalidInput, "PocketSphinx could not decode the recording");
  }
  ps_end_utt(decoder.ps);
  int32 score = 0;
  const char* hypothesis = ps_get_hyp(decoder.ps, &score);
  return hypothesis ? std::string(hypothesis) : std::string();
}

Speech phonemesFromLoudness(const std::vector<int16_t>& samples, int sampleRate) {
  if (samples.empty()) throw Error(ErrorKind::InvalidInput, "the recording holds no sound");
  const size_t hop = size_t(std::max(1, sampleRate / 100));
  std::vector<double> level, bright;
  for (size_t at = 0; at < samples.size(); at += hop) {
    double sum = 0.0, diff = 0.0;
    const size_t end = std::min(samples.size(), at + 2 * hop);
    for (size_t i = at; i < end; ++i) {
      sum += double(samples[i]) * samples[i];
      if (i > at) diff += std::pow(double(samples[i]) - samples[i - 1], 2.0);
    }
    level.push_back(std::sqrt(sum / double(end - at)));
    bright.push_back(sum > 0 ? diff / sum : 0.0);  // high for hiss (s, f, sh), low for vowels
  }
  std::vector<double> sorted = level;
  std::sort(sorted.begin(), sorted.end());
  const double loud = std::max(sorted[sorted.size() * 95 / 100], 1.0);
  Speech out;
  out.sampleRate = sampleRate;
  std::string shape = "-";
  for (size_t f = 0; f < level.size(); ++f) {
    const double l = level[f] / loud;
    std::string now = l < 0.06 ? "" : bright[f] > 1.2 ? "s" : l > 0.45 ? "a" : "e";
    if (now != shape && (f % 4 == 0 || now.empty() || shape == "-")) {  // at most every 40 ms, silences at once
      out.phonemes.push_back({now, int64_t(f * hop)});
      shape = now;
    }
  }
  out.samples = samples;
  return out;
}

}  // namespace facestyler
