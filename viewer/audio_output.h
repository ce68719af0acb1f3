// The viewer's sound: one mono clip at a time through the default audio
// device (SDL2), and the audio clock, the position of the sample being heard,
// which lip sync follows. With no audio device the clip "plays" silently on
// the wall clock, and available() says so.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace facestyler::viewer {

class AudioOutput {
public:
  explicit AudioOutput(int sampleRate);
  ~AudioOutput();
  AudioOutput(const AudioOutput&) = delete;
  AudioOutput& operator=(const AudioOutput&) = delete;

  bool available() const { return device_ != 0; }
  const std::string& unavailableReason() const { return reason_; }
  std::string driver() const;

  // Replaces whatever plays with `samples` (at the constructor's rate), from its start.
  void play(std::vector<int16_t> samples);
  void stop();
  // Seconds into the clip of the sample being heard now (device latency
  // accounted for); stays at the clip's end once it has played.
  double position() const;
  bool finished() const;
  double clipSeconds() const;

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
