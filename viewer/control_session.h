// The viewer driven by other programs (--control SPEC; docs/control.md): once
// a frame, the messages that arrived on the control channel become lines to
// say, stops, emotions, camera moves and a quit, each answered "ok" at once;
// the speech session's events (started, word, finished, interrupted, or an
// error) go back to the client whose message they answer.
#pragma once

#include "control/channel.h"

#include <map>
#include <string>
#include <utility>

namespace facestyler {
class TalkingHead;
}

namespace facestyler::viewer {

class Playback;

class ControlSession {
public:
  explicit ControlSession(control::ChannelOptions options);

  // Acts on what arrived; returns false once a client asked to quit (or
  // standard input, when that is the channel, closed).
  bool poll(Playback& playback, TalkingHead& scene);

private:
  void act(int client, const control::Message& m, Playback& playback, TalkingHead& scene);
  std::string tagFor(int client, const std::string& id);

  control::Channel channel_;
  std::map<std::string, std::pair<int, std::string>> tags_;  // a line's tag: its client and message id
  size_t nextTag_ = 0;
  bool quit_ = false;
};

}  // namespace facestyler::viewer
