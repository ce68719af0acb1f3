// The viewer driven by other programs (--control SPEC; docs/control.md): once
// a frame, the messages that arrived on the control channel become lines to
// say (whole, streamed in pieces, or recordings), stops, emotions, gaze,
// FAP frames, camera moves and a quit, each answered "ok" at once; the
// speech session's events (started, word, viseme, finished, interrupted, or
// an error) go back to the client whose message they answer.
#pragma once

#include "control/channel.h"

#include <atomic>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>

namespace facestyler {
class TalkingHead;
}

namespace facestyler::viewer {

class Playback;

// Limits on what waits to be said (each refusal an error event).
inline constexpr size_t kMaxWaitingLines = 64;
inline constexpr size_t kMaxWaitingText = 256 * 1024;        // bytes of text not yet spoken
inline constexpr double kMaxWaitingSeconds = 600.0;          // its length at the speaking rate, estimated
inline constexpr size_t kMaxSoundBytes = 64u * 1024 * 1024;  // sound sent in messages, not yet played

class ControlSession {
public:
  explicit ControlSession(control::ChannelOptions options);
  ~ControlSession();
  ControlSession(const ControlSession&) = delete;
  ControlSession& operator=(const ControlSession&) = delete;

  // Acts on what arrived (`seconds`: the frame clock the FAP feed plays on);
  // returns false once a client asked to quit (or standard input, when that
  // is the channel, closed).
  bool poll(Playback& playback, TalkingHead& scene, double seconds);

private:
  void act(int client, const control::Message& m, Playback& playback, TalkingHead& scene, double seconds);
  void say(int client, const control::Message& m, Playback& playback);
  std::string tagFor(int client, const std::string& id);
  // The message's sound in a private file, removed once played (or dropped).
  std::pair<std::string, std::shared_ptr<void>> soundFile(const std::string& base64, const std::string& id);

  control::Channel channel_;
  std::map<std::string, std::pair<int, std::string>> tags_;     // a line's tag: its client and message id
  std::map<std::pair<int, std::string>, std::string> streams_;  // a client's streamed line (its id): its tag
  size_t nextTag_ = 0;
  bool quit_ = false;
  std::filesystem::path soundDir_;  // made on first use, mode 0700
  size_t soundFiles_ = 0;
  std::shared_ptr<std::atomic<size_t>> soundBytes_ = std::make_shared<std::atomic<size_t>>(0);
};

}  // namespace facestyler::viewer
