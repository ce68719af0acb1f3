#include "speech/internal/speech_features.h"

#include "core/error.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace facestyler {

namespace {

constexpr int kMelBands = 26;
constexpr int kCepstra = SpeechFeatures::kDims / 2;
static_assert(kMelBands <= SpeechFeatures::kDims, "a frame's band powers are kept in its row");

double hzToMel(double hz) { return 2595.0 * std::log10(1.0 + hz / 700.0); }
double melToHz(double mel) { return 700.0 * (std::pow(10.0, mel / 2595.0) - 1.0); }

int hopOf(int sampleRate) { return std::max(1, sampleRate / 100); }

}  // namespace

SpeechFeatures speechFeatures(const std::vector<int16_t>& samples, int sampleRate) {
  if (sampleRate < 8000) throw Error(ErrorKind::InvalidInput, "speech features need at least 8 kHz sound");
  const int hop = hopOf(sampleRate);
  const int window = sampleRate * 25 / 1000;
  int fft = 1;
  while (fft < window) fft *= 2;
  const size_t frames = samples.size() / size_t(hop) + 1;

  // Triangular mel filters from 80 Hz to min(8 kHz, Nyquist).
  const double lo = hzToMel(80.0), hi = hzToMel(std::min(8000.0, sampleRate / 2.0));
  std::vector<int> edges(kMelBands + 2);
  for (int b = 0; b < kMelBands + 2; ++b)
    edges[size_t(b)] = int(std::floor(melToHz(lo + (hi - lo) * b / (kMelBands + 1)) * fft / sampleRate));
  std::vector<float> hamming(static_cast<size_t>(window));
  for (int i = 0; i < window; ++i)
    hamming[size_t(i)] = float(0.54 - 0.46 * std::cos(2.0 * std::numbers::pi * i / (window - 1)));

  SpeechFeatures out;
  out.frames = int64_t(frames);
  out.values.assign(frames * size_t(SpeechFeatures::kDims), 0.0f);
  const auto at = [&](size_t f, size_t d) -> float& { return out.values[f * size_t(SpeechFeatures::kDims) + d]; };
  // Each frame's mel band powers first (in the rows the cepstra will take)...
  cv::Mat frame(1, fft, CV_32F), spectrum;
  std::vector<double> power(size_t(fft / 2 + 1));
  double total = 0.0;
  for (size_t f = 0; f < frames; ++f) {
    frame.setTo(0.0f);
    const int64_t start = int64_t(f) * hop - window / 2;
    float* x = frame.ptr<float>();
    float previous = 0.0f;
    for (int i = 0; i < window; ++i) {
      const int64_t s = start + i;
      const float v = s >= 0 && s < int64_t(samples.size()) ? float(samples[size_t(s)]) / 32768.0f : 0.0f;
      x[i] = (v - 0.97f * previous) * hamming[size_t(i)];  // pre-emphasis, then the window
      previous = v;
    }
    cv::dft(frame, spectrum, cv::DFT_COMPLEX_OUTPUT);
    const auto* c = spectrum.ptr<cv::Vec2f>();
    for (int k = 0; k <= fft / 2; ++k) power[size_t(k)] = double(c[k][0]) * c[k][0] + double(c[k][1]) * c[k][1];
    for (int b = 0; b < kMelBands; ++b) {
      double sum = 0.0;
      const int l = edges[size_t(b)], m = edges[size_t(b) + 1], r = edges[size_t(b) + 2];
      for (int k = l; k <= r && k <= fft / 2; ++k) {
        const double w = k <= m ? (m > l ? double(k - l) / (m - l) : 1.0) : (r > m ? double(r - k) / (r - m) : 1.0);
        sum += w * power[size_t(k)];
      }
      at(f, size_t(b)) = float(sum);
      total += sum;
    }
  }
  // ... then their logarithms over a floor 30 dB under the utterance's mean
  // band power, so a synthesiser's digital silence and a room's quiet hiss
  // read as the same silence, and the cepstra.
  const double floor = 1e-3 * total / double(frames * size_t(kMelBands)) + 1e-12;
  cv::Mat logMel(1, kMelBands, CV_32F), cepstrum;
  for (size_t f = 0; f < frames; ++f) {
    for (int b = 0; b < kMelBands; ++b) logMel.at<float>(0, b) = float(std::log(double(at(f, size_t(b))) + floor));
    cv::dct(logMel, cepstrum);
    for (int k = 0; k < kCepstra; ++k) at(f, size_t(k)) = cepstrum.at<float>(0, k);
  }
  // Deltas over +-2 frames.
  for (size_t f = 0; f < frames; ++f)
    for (int k = 0; k < kCepstra; ++k) {
      const auto c = [&](int64_t g) { return at(size_t(std::clamp<int64_t>(g, 0, int64_t(frames) - 1)), size_t(k)); };
      const int64_t g = int64_t(f);
      at(f, size_t(kCepstra) + size_t(k)) = float((c(g + 1) - c(g - 1) + 2.0 * (c(g + 2) - c(g - 2))) / 10.0);
    }
  // Each dimension to zero mean, unit variance: speaker and channel apart.
  for (size_t d = 0; d < size_t(SpeechFeatures::kDims); ++d) {
    double mean = 0.0, sq = 0.0;
    for (size_t f = 0; f < frames; ++f) mean += at(f, d);
    mean /= double(frames);
    for (size_t f = 0; f < frames; ++f) sq += (at(f, d) - mean) * (at(f, d) - mean);
    const double sd = std::sqrt(sq / double(frames)) + 1e-6;
    for (size_t f = 0; f < frames; ++f) at(f, d) = float((at(f, d) - mean) / sd);
  }
  return out;
}

}  // namespace facestyler
