#include "speech/forced_alignment.h"

#include "core/error.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace facestyler {

namespace {

constexpr int kMelBands = 26;
constexpr int kCepstra = 13;
// A match is confident when at least this share of its steps are diagonal
// (both sounds advancing together): the same words in another voice keep
// ~0.7, a different sentence wanders in runs of one sound against many (~0.4).
constexpr double kConfidentDiagonal = 0.55;
// ... and its frames are closer than this on average (the normalised features
// of unrelated sounds, noise, lie about sqrt(2 x 26) = 7.2 apart).
constexpr double kConfidentCost = 6.45;

double hzToMel(double hz) { return 2595.0 * std::log10(1.0 + hz / 700.0); }
double melToHz(double mel) { return 700.0 * (std::pow(10.0, mel / 2595.0) - 1.0); }

int hopOf(int sampleRate) { return std::max(1, sampleRate / 100); }

}  // namespace

std::vector<std::vector<float>> speechFeatures(const std::vector<int16_t>& samples, int sampleRate) {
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

  std::vector<std::vector<float>> out(frames, std::vector<float>(2 * kCepstra));
  cv::Mat frame(1, fft, CV_32F), spectrum, logMel(1, kMelBands, CV_32F), cepstrum;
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
    std::vector<double> power(size_t(fft / 2 + 1));
    for (int k = 0; k <= fft / 2; ++k) power[size_t(k)] = double(c[k][0]) * c[k][0] + double(c[k][1]) * c[k][1];
    for (int b = 0; b < kMelBands; ++b) {
      double sum = 0.0;
      const int l = edges[size_t(b)], m = edges[size_t(b) + 1], r = edges[size_t(b) + 2];
      for (int k = l; k <= r && k <= fft / 2; ++k) {
        const double w = k <= m ? (m > l ? double(k - l) / (m - l) : 1.0) : (r > m ? double(r - k) / (r - m) : 1.0);
        sum += w * power[size_t(k)];
      }
      logMel.at<float>(0, b) = float(std::log(sum + 1e-10));
    }
    cv::dct(logMel, cepstrum);
    for (int k = 0; k < kCepstra; ++k) out[f][size_t(k)] = cepstrum.at<float>(0, k);
  }
  // Deltas over +-2 frames.
  for (size_t f = 0; f < frames; ++f)
    for (int k = 0; k < kCepstra; ++k) {
      const auto at = [&](int64_t g) { return out[size_t(std::clamp<int64_t>(g, 0, int64_t(frames) - 1))][size_t(k)]; };
      const int64_t g = int64_t(f);
      out[f][size_t(kCepstra) + size_t(k)] = float((at(g + 1) - at(g - 1) + 2.0 * (at(g + 2) - at(g - 2))) / 10.0);
    }
  // Each dimension to zero mean, unit variance: speaker and channel apart.
  for (size_t d = 0; d < 2 * size_t(kCepstra); ++d) {
    double mean = 0.0, sq = 0.0;
    for (const auto& row : out) mean += row[d];
    mean /= double(frames);
    for (const auto& row : out) sq += (row[d] - mean) * (row[d] - mean);
    const double sd = std::sqrt(sq / double(frames)) + 1e-6;
    for (auto& row : out) row[d] = float((row[d] - mean) / sd);
  }
  return out;
}

namespace {

struct Match {
  std::vector<int64_t> firstRow;  // for each column j, the first row matched to it
  double meanCost = 0.0;          // the mean frame distance along the match
  double diagonal = 0.0;          // the share of diagonal steps
};

using Features = std::vector<std::vector<float>>;

// The cheapest monotone match of rows a to columns b within the band.
Match match(const Features& a, const Features& b, const AlignmentOptions& options, bool report) {
  const int64_t n = int64_t(a.size()), m = int64_t(b.size());
  // The band: |j - i*m/n| <= w.
  const int64_t w = int64_t(options.bandSeconds * 100.0) + std::abs(n - m) / 4 + 2;
  const int64_t width = 2 * w + 1;
  if (n * width > (int64_t(1) << 28))
    throw Error(ErrorKind::Limit, "the recording (" + std::to_string(n / 100) +
                                      " s) is too long to align in one piece " + "against its transcript's " +
                                      std::to_string(m / 100) + " s");
  const auto centre = [&](int64_t i) { return n > 1 ? i * (m - 1) / (n - 1) : 0; };
  constexpr float kInf = std::numeric_limits<float>::infinity();
  std::vector<float> previous(size_t(width), kInf), current(size_t(width), kInf);
  std::vector<uint8_t> step(size_t(n * width), 0);  // 0 diagonal, 1 from i-1, 2 from j-1
  for (int64_t i = 0; i < n; ++i) {
    std::fill(current.begin(), current.end(), kInf);
    const int64_t c = centre(i), cPrev = i > 0 ? centre(i - 1) : 0;
    for (int64_t k = 0; k < width; ++k) {
      const int64_t j = c - w + k;
      if (j < 0 || j >= m) continue;
      float cost = 0.0f;
      for (size_t d = 0; d < a[size_t(i)].size(); ++d) {
        const float diff = a[size_t(i)][d] - b[size_t(j)][d];
        cost += diff * diff;
      }
      cost = std::sqrt(cost);
      if (i == 0 && j == 0) {
        current[size_t(k)] = cost;
        continue;
      }
      float best = kInf;
      uint8_t from = 0;
      const auto prevAt = [&](int64_t jj) {  // previous row, column jj
        const int64_t kk = jj - (cPrev - w);
        return i > 0 && kk >= 0 && kk < width ? previous[size_t(kk)] : kInf;
      };
      if (const float d = prevAt(j - 1); d < best) best = d, from = 0;
      if (const float d = prevAt(j); d < best) best = d, from = 1;
      if (k > 0 && current[size_t(k - 1)] < best) best = current[size_t(k - 1)], from = 2;
      if (best == kInf) continue;
      current[size_t(k)] = best + cost;
      step[size_t(i * width + k)] = from;
    }
    std::swap(previous, current);
    if (report && options.progress && (i % 1000 == 0 || i == n - 1)) options.progress(double(i + 1) / double(n));
  }
  // Back from (n-1, m-1).
  Match out;
  out.firstRow.assign(size_t(m), -1);
  int64_t i = n - 1, j = m - 1;
  if (std::abs(j - centre(i)) > w)
    throw Error(ErrorKind::InvalidInput, "the recording and its transcript cannot be aligned");
  const double total = previous[size_t(j - (centre(i) - w))];
  int64_t steps = 1, diagonals = 0;
  while (i >= 0 && j >= 0) {
    out.firstRow[size_t(j)] = i;
    if (i == 0 && j == 0) break;
    const uint8_t from = step[size_t(i * width + (j - (centre(i) - w)))];
    diagonals += from == 0;
    if (from == 0) --i, --j;
    else if (from == 1)
      --i;
    else
      --j;
    ++steps;
  }
  out.meanCost = total / double(steps);
  out.diagonal = double(diagonals) / double(steps);
  return out;
}

}  // namespace

Speech alignToRecording(const Speech& synthetic, std::vector<int16_t> recording, const AlignmentOptions& options,
                        AlignmentQuality* quality) {
  if (recording.empty()) throw Error(ErrorKind::InvalidInput, "the recording holds no sound");
  const int rate = synthetic.sampleRate;
  const int hop = hopOf(rate);
  const Features a = speechFeatures(recording, rate);          // the recording: rows i
  const Features b = speechFeatures(synthetic.samples, rate);  // the synthesis: columns j
  const int64_t m = int64_t(b.size());
  Match found = match(a, b, options, true);
  if (quality) {
    quality->meanCost = found.meanCost;
    quality->diagonal = found.diagonal;
    quality->confident = found.diagonal >= kConfidentDiagonal && found.meanCost <= kConfidentCost;
  }
  std::vector<int64_t>& firstRow = found.firstRow;
  for (int64_t jj = 1; jj < m; ++jj)  // columns the path skipped keep the order
    if (firstRow[size_t(jj)] < 0) firstRow[size_t(jj)] = firstRow[size_t(jj - 1)];
  for (int64_t& r : firstRow) r = std::max<int64_t>(r, 0);
  const auto place = [&](int64_t sample) {
    const int64_t frame = std::clamp<int64_t>(sample / hop, 0, m - 1);
    return std::min<int64_t>(firstRow[size_t(frame)] * hop, int64_t(recording.size()));
  };

  Speech out;
  out.sampleRate = rate;
  for (const TimedPhoneme& p : synthetic.phonemes) out.phonemes.push_back({p.ipa, place(p.sample)});
  for (int64_t s : synthetic.wordStarts) out.wordStarts.push_back(place(s));
  for (size_t k = 1; k < out.phonemes.size(); ++k)  // monotone, as the path
    out.phonemes[k].sample = std::max(out.phonemes[k].sample, out.phonemes[k - 1].sample);
  out.samples = std::move(recording);
  return out;
}

}  // namespace facestyler
