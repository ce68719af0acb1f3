// The viewer's sound: one mono clip at a time through the default audio
// device (SDL2), and the audio clock, the position of the sample being heard,
// which lip sync follows (a live::AudioSink). With no audio device the clip
// "plays" silently on the wall clock, and available() says so.
#pragma once

#include "live/audio_sink.h"

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace facestyler::viewer {

class AudioOutput final : public live::AudioSink {
public:
  explicit AudioOutput(int sampleRate);
  ~AudioOutput() override;
  AudioOutput(const AudioOutput&) = delete;
  AudioOutput& operator=(const AudioOutput&) = delete;

  bool available() const { return device_ != 0; }
  std::string unavailable() const override { return reason_; }
  std::string driver() const;

  void play(std::vector<int16_t> samples) override;  // at the constructor's rate
  size_t append(const std::vector<int16_t>& samples) override;
  void stop() override;
  // Device latency accounted for.
  double position() const override;
  double clipSeconds() const override;
  int sampleRate() const override { return rate_; }
  // The device takes a buffer when it asks for one, then plays it: up to two buffers.
  double latency() const override { return device_ ? 2.0 * bufferSamples_ / rate_ : 0.0; }

private:
  struct Shared;
  using Clock = std::chrono::steady_clock;
  int rate_;
  uint32_t device_ = 0;
  int bufferSamples_ = 0;
  std::string reason_;
  std::unique_ptr<Shared> shared_;
  Clock::time_point silentStart_;
  static void callback(void* user, uint8_t* stream, int bytes);
};

}  // namespace facestyler::viewer
