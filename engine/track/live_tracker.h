// Tracking as frames arrive (the viewer's and serve's --track): a webcam, a
// generated source, or a file played at its own rate, read and tracked on a
// thread of its own; the newest pose and expression are there to take each
// frame the head draws. Causal throughout: the resting face is learnt from
// the first second with a face, the lids against the eyes' open opening so
// far, the filters look back only. Every frame tracked is kept, so the whole
// stream can be written when the track ends.
#pragma once

#include "track/video_track.h"

#include <chrono>
#include <memory>
#include <optional>
#include <string>

namespace facestyler {

struct LivePose {
  FapValues values{};  // the tracked FAPs (trackedFaps()); the rest 0
  glm::vec3 translation{0.0f};
  bool face = false;
  long long frame = -1;                           // the source frame it came from (-1: none yet)
  std::chrono::steady_clock::time_point arrived;  // when that frame was read
};

class LiveTracker {
public:
  // Opens `source` (throws as VideoReader does) and starts tracking it. A
  // file is paced to its own frame times; a device as it delivers. `head`
  // and `rig` must outlive the tracker.
  LiveTracker(const std::string& source, const GenericHead& head, const AnimationRig& rig,
              const TrackOptions& options = {});
  ~LiveTracker();  // stops and joins
  LiveTracker(const LiveTracker&) = delete;
  LiveTracker& operator=(const LiveTracker&) = delete;

  LivePose latest() const;
  // The newest tracked FAPs laid over `values` (nothing before the first
  // frame); a frame laid for the first time adds its delay from arrival.
  void applyTo(FapValues& values);
  // Those delays, milliseconds: from a frame's arrival to its pose taken for drawing.
  std::vector<double> delaysMs() const;
  const VideoSourceInfo& source() const;
  // False once the source has ended (a file's end, a device gone) or stop().
  bool running() const;
  void stop();
  // Why the source stopped, when it failed ("the device stopped delivering
  // frames", naming it); empty at a clean end.
  std::string error() const;
  // Every frame tracked so far, at the source's rate (written on SIGINT, quit
  // or --seconds: the header holds the count).
  FapStream stream() const;
  long long framesTracked() const;

private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace facestyler
