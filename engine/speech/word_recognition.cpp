#include "speech/internal/word_recognition.h"

#include "core/error.h"

#include <pocketsphinx.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace facestyler {

namespace {

constexpr const char* kModelDir = "/usr/share/pocketsphinx/model/en-us";
constexpr size_t kFrame = 160;         // 10 ms at 16 kHz
constexpr size_t kShortest = 400;      // frames: an utterance is cut at a pause once it is 4 s long
                                       // (and 2 s or more follow) ...
constexpr size_t kLongest = 3000;      // ... and by 30 s at the latest
constexpr size_t kPauseFrames = 25;    // a pause: 250 ms ...
constexpr double kQuiet = 0.05;        // ... under 5% of the loud level (-26 dB)
constexpr unsigned kMostDecoders = 4;  // each holds its model: ~40 MB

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
    // At most 3,000 active HMMs and 5 word exits a frame: the default search
    // is unbounded and 1.5-2x slower, for the same words on this bench's voices.
    config = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", hmm.c_str(), "-lm", lm.c_str(), "-dict", dict.c_str(),
                         "-maxhmmpf", "3000", "-maxwpf", "5", "-logfn", "/dev/null", nullptr);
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

  std::string decode(const int16_t* samples, size_t count) {
    if (ps_start_utt(ps) < 0) throw Error(ErrorKind::InvalidInput, "PocketSphinx could not start");
    constexpr size_t kChunk = 16000;
    for (size_t at = 0; at < count; at += kChunk)
      if (ps_process_raw(ps, samples + at, std::min(kChunk, count - at), FALSE, FALSE) < 0)
        throw Error(ErrorKind::InvalidInput, "PocketSphinx could not decode the recording");
    ps_end_utt(ps);
    int32 score = 0;
    const char* hypothesis = ps_get_hyp(ps, &score);
    return hypothesis ? std::string(hypothesis) : std::string();
  }
};

// Decoders load in a few hundred milliseconds; they are kept for the next recording.
class DecoderPool {
public:
  std::unique_ptr<Decoder> take() {
    {
      std::lock_guard lock(mutex_);
      if (!idle_.empty()) {
        std::unique_ptr<Decoder> d = std::move(idle_.back());
        idle_.pop_back();
        return d;
      }
    }
    return std::make_unique<Decoder>();
  }
  void give(std::unique_ptr<Decoder> d) {
    std::lock_guard lock(mutex_);
    idle_.push_back(std::move(d));
  }

private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<Decoder>> idle_;
};

DecoderPool& decoders() {
  static DecoderPool pool;
  return pool;
}

}  // namespace

std::vector<size_t> utteranceCuts(const std::vector<int16_t>& samples) {
  const size_t frames = (samples.size() + kFrame - 1) / kFrame;
  std::vector<double> level(frames);
  for (size_t f = 0; f < frames; ++f) {
    double sum = 0.0;
    const size_t end = std::min(samples.size(), (f + 1) * kFrame);
    for (size_t i = f * kFrame; i < end; ++i) sum += double(samples[i]) * samples[i];
    level[f] = std::sqrt(sum / double(end - f * kFrame));
  }
  std::vector<double> sorted = level;
  std::nth_element(sorted.begin(), sorted.begin() + ptrdiff_t(frames * 95 / 100), sorted.end());
  const double quiet = kQuiet * std::max(sorted[frames * 95 / 100], 1.0);
  std::vector<size_t> pauses;  // the middle frame of each pause
  for (size_t f = 0, run = 0; f <= frames; ++f) {
    if (f < frames && level[f] < quiet) {
      ++run;
      continue;
    }
    if (run >= kPauseFrames) pauses.push_back(f - run / 2 - 1);
    run = 0;
  }
  std::vector<size_t> cuts;
  size_t start = 0, next = 0;
  for (;;) {
    while (next < pauses.size() && pauses[next] < start + kShortest) ++next;
    if (next < pauses.size() && pauses[next] <= start + kLongest && pauses[next] + kShortest / 2 <= frames) {
      start = pauses[next];
    } else if (frames > start + kLongest) {  // no pause soon enough: the quietest frame of its last 10 s
      const auto from = level.begin() + ptrdiff_t(start + kLongest - 1000),
                 to = level.begin() + ptrdiff_t(start + kLongest);
      start = size_t(std::min_element(from, to) - level.begin());
    } else {
      break;
    }
    cuts.push_back(start * kFrame);
  }
  return cuts;
}

std::string recognizeWords(const std::vector<int16_t>& samples16k, const std::function<void(double)>& progress) {
  if (samples16k.empty()) throw Error(ErrorKind::InvalidInput, "the recording holds no sound");
  std::vector<size_t> bounds = utteranceCuts(samples16k);
  bounds.insert(bounds.begin(), 0);
  bounds.push_back(samples16k.size());
  const size_t utterances = bounds.size() - 1;
  // One recording at a time, and every decoder made before any decodes:
  // PocketSphinx's log file is global, and making a decoder resets it.
  static std::mutex oneAtATime;
  std::lock_guard recognising(oneAtATime);
  const size_t threads =
      std::min<size_t>(utterances, std::clamp(std::thread::hardware_concurrency(), 1u, kMostDecoders));
  std::vector<std::unique_ptr<Decoder>> taken;
  for (size_t t = 0; t < threads; ++t) taken.push_back(decoders().take());
  std::vector<std::string> heard(utterances);
  std::atomic<size_t> next{0}, doneSamples{0};
  std::mutex reporting;
  std::exception_ptr failure;
  const auto work = [&](Decoder& decoder) {
    try {
      for (size_t k; (k = next++) < utterances;) {
        heard[k] = decoder.decode(samples16k.data() + bounds[k], bounds[k + 1] - bounds[k]);
        const size_t done = doneSamples += bounds[k + 1] - bounds[k];
        std::lock_guard lock(reporting);
        if (progress) progress(double(done) / double(samples16k.size()));
      }
    } catch (...) {
      std::lock_guard lock(reporting);
      if (!failure) failure = std::current_exception();
      next = utterances;
    }
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(work, std::ref(*taken[t]));
  work(*taken[0]);
  for (std::thread& t : pool) t.join();
  for (std::unique_ptr<Decoder>& d : taken) decoders().give(std::move(d));
  if (failure) std::rethrow_exception(failure);
  std::string words;
  for (const std::string& h : heard)
    if (!h.empty()) words += (words.empty() ? "" : " ") + h;
  return words;
}

}  // namespace facestyler
