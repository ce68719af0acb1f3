// A live head driven by other programs (the viewer's --control SPEC and
// facestyler serve; docs/control.md): once a frame, the messages that arrived on the control channel become lines to
// say (whole, streamed in pieces, or recordings), stops, emotions, gaze,
// FAP frames, camera moves and a quit, each answered "ok" at once; the
// speech session's events (started, word, viseme, finished, interrupted, or
// an error) go back to the client whose message they answer.
#pragma once

#include "control/channel.h"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace facestyler {
class TalkingHead;
}
namespace facestyler::live {
class LiveHead;
}

namespace facestyler::serve {

// Limits on what waits to be said (each refusal an error event).
inline constexpr size_t kMaxWaitingLines = 64;
inline constexpr size_t kMaxWaitingText = 256 * 1024;        // bytes of text not yet spoken
inline constexpr double kMaxWaitingSeconds = 600.0;          // its length at the speaking rate, estimated
inline constexpr size_t kMaxSoundBytes = 64u * 1024 * 1024;  // sound sent in messages, not yet played

// How quickly the head answered, for the bench (seconds each).
struct ControlTimes {
  std::vector<double> sayToSound;     // a say's arrival to its first sample heard (handed over + the sink's latency)
  std::vector<double> sayToScreen;    // to the first frame of the line presented
  std::vector<double> stopToScreen;   // a stop's arrival (while a line spoke) to the first frame presented without it
  std::vector<double> stopToSilence;  // to the last of its sound heard (cut, + the sink's latency)
  std::vector<int> stopFrames;        // frames presented from its arrival to that one, that one included
};

class ControlSession {
public:
  explicit ControlSession(control::ChannelOptions options);
  ~ControlSession();
  ControlSession(const ControlSession&) = delete;
  ControlSession& operator=(const ControlSession&) = delete;

  // Acts on what arrived (`seconds`: the frame clock the FAP feed plays on);
  // returns false once a client asked to quit (or standard input, when that
  // is the channel, closed).
  bool poll(live::LiveHead& head, TalkingHead& scene, double seconds);
  // A frame was presented (on screen, or written): the latencies it ends.
  void presented(std::chrono::steady_clock::time_point at);
  const ControlTimes& times() const { return times_; }

private:
  using Time = std::chrono::steady_clock::time_point;
  void act(const control::Incoming& in, live::LiveHead& head, TalkingHead& scene, double seconds);
  void say(const control::Incoming& in, live::LiveHead& head);
  std::string tagFor(int client, const std::string& id);
  // The message's sound in a private file, removed once played (or dropped).
  std::pair<std::string, std::shared_ptr<void>> soundFile(const std::string& base64, const std::string& id);

  control::Channel channel_;
  std::map<std::string, std::pair<int, std::string>> tags_;     // a line's tag: its client and message id
  std::map<std::pair<int, std::string>, std::string> streams_;  // a client's streamed line (its id): its tag
  std::map<std::string, Time> arrived_;                         // a line's tag: when its (first) message arrived
  std::vector<Time> toScreen_, stopToScreen_;                   // arrivals waiting for the next frame presented
  Time lastPresented_{};
  ControlTimes times_;
  size_t nextTag_ = 0;
  bool quit_ = false;
  std::filesystem::path soundDir_;  // made on first use, mode 0700
  size_t soundFiles_ = 0;
  std::shared_ptr<std::atomic<size_t>> soundBytes_ = std::make_shared<std::atomic<size_t>>(0);
};

}  // namespace facestyler::serve
