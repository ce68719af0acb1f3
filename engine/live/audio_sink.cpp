#include "audio_sink.h"

#include <algorithm>
#include <cmath>

namespace facestyler::live {

void ManualSink::play(std::vector<int16_t> samples) {
  clip_ = std::move(samples);
  at_ = 0;
}

size_t ManualSink::append(const std::vector<int16_t>& samples) {
  const size_t gap = at_ > clip_.size() ? at_ - clip_.size() : 0;
  clip_.resize(clip_.size() + gap, 0);
  clip_.insert(clip_.end(), samples.begin(), samples.end());
  return gap;
}

void ManualSink::stop() {
  // What is heard next fades out over 5 ms, and the clip ends there.
  const size_t from = std::min(at_, clip_.size());
  const size_t to = std::min(clip_.size(), from + size_t(rate_ / 200));
  for (size_t i = from; i < to; ++i) clip_[i] = int16_t(double(clip_[i]) * double(to - i) / double(to - from + 1));
  clip_.resize(to);
}

std::vector<int16_t> ManualSink::advance(double seconds) {
  carry_ += std::max(seconds, 0.0) * rate_;
  const auto n = size_t(std::floor(carry_));
  carry_ -= double(n);
  return advanceSamples(n);
}

std::vector<int16_t> ManualSink::advanceSamples(size_t n) {
  std::vector<int16_t> out(n, 0);
  for (size_t i = 0; i < n; ++i)
    if (at_ + i < clip_.size()) out[i] = clip_[at_ + i];
  at_ += n;
  return out;
}

}  // namespace facestyler::live
