// Where a live head's sound goes, and the clock its mouth follows: the
// viewer's audio device (viewer/audio_output.h), or a clock the caller
// advances (a headless renderer writing frames, the tests). A sink holds one
// clip: play() replaces it, append() extends it without a break, position()
// is the sample being heard, in seconds from the clip's start.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace facestyler::live {

class AudioSink {
public:
  virtual ~AudioSink() = default;
  // Replaces whatever plays with `samples`, from their start.
  virtual void play(std::vector<int16_t> samples) = 0;
  // Adds `samples` after the clip's end. If the clip ran out before them, the
  // silence heard meanwhile becomes part of the clip (the clock never jumps
  // back); returns how many samples of it came before `samples`.
  virtual size_t append(const std::vector<int16_t>& samples) = 0;
  // Cuts the sound now (a few milliseconds' fade, no click); the clip ends where it was heard.
  virtual void stop() = 0;
  // Seconds into the clip of the sample being heard; stays at its end once played.
  virtual double position() const = 0;
  virtual double clipSeconds() const = 0;
  bool finished() const { return position() >= clipSeconds(); }
  virtual int sampleRate() const = 0;
  // Seconds from a sample handed over (play, append) to when it can first be heard.
  virtual double latency() const { return 0.0; }
  // Why nothing is heard (no audio device: the clip plays silently on the wall clock), "" if it is.
  virtual std::string unavailable() const { return {}; }
};

// A sink whose clock moves only when told: advance(seconds) hears that much
// more (a frame of a headless video, a test's step). The samples heard are
// kept for those who want them (heard()).
class ManualSink : public AudioSink {
public:
  explicit ManualSink(int sampleRate) : rate_(sampleRate) {}
  void play(std::vector<int16_t> samples) override;
  size_t append(const std::vector<int16_t>& samples) override;
  void stop() override;
  double position() const override { return double(std::min(at_, clip_.size())) / rate_; }
  double clipSeconds() const override { return double(clip_.size()) / rate_; }
  int sampleRate() const override { return rate_; }
  // Hears `seconds` more; returns the samples heard (silence past the clip's end).
  std::vector<int16_t> advance(double seconds);
  std::vector<int16_t> advanceSamples(size_t n);  // exactly n samples more

private:
  int rate_;
  std::vector<int16_t> clip_;
  size_t at_ = 0;       // samples heard since the clip started (may run past its end)
  double carry_ = 0.0;  // fractions of a sample not yet heard
};

}  // namespace facestyler::live
