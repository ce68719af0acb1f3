// The control channel's transport: JSON lines from other programs, on
// standard input, a Unix socket (mode 0600) or a loopback TCP port (a token
// first). One thread polls every connection; the program takes what arrived
// once a frame and sends events back to the client that asked. Malformed
// messages and over-long lines reach the program as errors to send back in
// their place; floods and unauthenticated TCP messages are answered here and
// never reach it; a client that leaves mid-line stops nothing else.
#pragma once

#include "control/protocol.h"

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace facestyler::control {

struct ChannelOptions {
  std::string spec;          // "stdin", "unix:PATH" or "tcp:HOST:PORT"
  std::string tokenFile;     // TCP: the token is read from here, or made and written here (0600)
  bool allowRemote = false;  // TCP on an address other than loopback
  int maxClients = 16;
  double messagesPerSecond = 50;  // a client's sustained rate (bursts of twice as many)
  size_t maxOutbox = 1 << 20;     // bytes of events waiting for a client that does not read: then it is dropped
  std::function<void(const std::string&)> note;  // where it listens, clients coming and going
};

// A message, or the error that answers a line that was not one: both in the
// order they arrived, so a client's answers keep the order of its lines.
struct Incoming {
  int client = 0;
  std::optional<Message> message;
  std::string id = "null";  // the message's, where the line had one
  std::string error;        // why the line is not a message
  std::chrono::steady_clock::time_point arrived = std::chrono::steady_clock::now();  // read off its connection
};

class Channel {
public:
  // Throws Error naming the spec: malformed, a remote address without
  // allowRemote, a socket that cannot be made or bound.
  explicit Channel(ChannelOptions options);
  ~Channel();  // closes every connection, removes the Unix socket
  Channel(const Channel&) = delete;
  Channel& operator=(const Channel&) = delete;

  std::vector<Incoming> take();                    // what arrived since the last call, in order of arrival
  void send(int client, const std::string& line);  // an event line (the newline is added); ignored once it left
  bool inputClosed() const;                        // stdin: the other side closed it

private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace facestyler::control
