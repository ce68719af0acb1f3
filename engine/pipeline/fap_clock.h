// Playback position in a FAP stream: its own frame rate, a speed factor,
// pause, single steps, looping.
#pragma once

#include <cstddef>

namespace facestyler {

class FapClock {
public:
  FapClock(double fps, size_t frames) : fps_(fps > 0 ? fps : 25.0), frames_(frames) {}

  void advance(double seconds);  // wall time since the last call
  size_t frame() const {
    if (!frames_) return 0;
    const auto f = size_t(position_);
    return loop_ ? f % frames_ : (f < frames_ ? f : frames_ - 1);
  }
  bool finished() const { return !loop_ && frames_ && position_ >= double(frames_); }

  void setSpeed(double s) { speed_ = s < 0.05 ? 0.05 : (s > 20.0 ? 20.0 : s); }
  double speed() const { return speed_; }
  void setPaused(bool p) { paused_ = p; }
  bool paused() const { return paused_; }
  void setLoop(bool l) { loop_ = l; }
  bool loop() const { return loop_; }
  void step(int frames);  // pauses and moves by whole frames

private:
  double fps_;
  size_t frames_;
  double position_ = 0.0;  // in frames
  double speed_ = 1.0;
  bool paused_ = false;
  bool loop_ = true;
};

}  // namespace facestyler
