// The control channel (control/protocol.h, control/channel.h): lines read
// into messages or reasons, events written, and a Unix socket carrying both
// for two clients at once, with an over-long line, a flood and a client
// leaving mid-line. (The viewer's use of it: tests/cli/viewer_control.py.)
#include "control/channel.h"
#include "control/protocol.h"
#include "core/error.h"
#include "expect_error.h"

#include <gtest/gtest.h>

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

using namespace facestyler;
namespace fs = std::filesystem;

TEST(ControlProtocol, ReadsMessagesAndNamesWhatIsWrong) {
  const control::Parsed say = control::parseLine(
      R"({"id": 7, "op": "say", "text": "Hello", "voice": "en-us", "rate": 200, "mode": "interrupt"})");
  ASSERT_TRUE(say.message) << say.error;
  EXPECT_EQ(say.message->id, "7");
  EXPECT_EQ(say.message->op, control::Op::Say);
  EXPECT_EQ(say.message->text, "Hello");
  EXPECT_EQ(say.message->voice, "en-us");
  EXPECT_EQ(say.message->rate, 200);
  EXPECT_TRUE(say.message->interrupt);
  const control::Parsed audio = control::parseLine(R"({"id": "a", "op": "say_audio", "path": "v.wav"})");
  ASSERT_TRUE(audio.message);
  EXPECT_EQ(audio.message->id, "\"a\"");
  EXPECT_EQ(audio.message->path, "v.wav");

  const auto reason = [](std::string_view line) {
    const control::Parsed p = control::parseLine(line);
    EXPECT_FALSE(p.message) << line;
    return p.id + " " + p.error;
  };
  EXPECT_EQ(reason("{"), "null not JSON: \"{\"");
  EXPECT_EQ(reason("[1]"), "null a message is a JSON object with \"id\" and \"op\"");
  EXPECT_EQ(reason(R"({"op": "stop"})"), "null \"id\" is missing (a number or a string, echoed in the answers)");
  EXPECT_EQ(reason(R"({"id": [1], "op": "stop"})"), "null \"id\" must be a number or a string");
  EXPECT_EQ(reason(R"({"id": 1})"), "1 \"op\" is missing or not a string");
  EXPECT_EQ(reason(R"({"id": 2, "op": "say", "text": 3})"), "2 say: \"text\" must be a string");
  EXPECT_EQ(reason(R"({"id": 3, "op": "say", "text": " "})"), "3 say: \"text\" is empty");
  EXPECT_EQ(reason(R"({"id": 4, "op": "say", "text": "a", "mode": "now"})"),
            "4 say: \"mode\" must be \"queue\" or \"interrupt\", not \"now\"");
  EXPECT_EQ(reason(R"({"id": 5, "op": "emotion", "name": "joy", "intensity": 2})"),
            "5 emotion: \"intensity\" must lie in 0..1");
  EXPECT_EQ(reason(R"({"id": 6, "op": "say", "stream": true})"),
            "6 say: \"text\" is missing (a stream's piece, or \"end\": true)");
  EXPECT_EQ(reason(R"({"id": 6, "op": "say", "text": "a", "end": true})"),
            "6 say: \"end\" is for a stream's pieces (\"stream\": true)");
  EXPECT_EQ(reason(R"({"id": 9, "op": "say_audio", "data": "a$b="})"),
            "9 say_audio: \"data\" is not base64 (the letters, digits, '+' and '/', then up to two '=')");
  EXPECT_EQ(reason(R"({"id": 9, "op": "say_audio", "data": "abcde"})"),
            "9 say_audio: \"data\" is not base64 (its length is wrong)");
  EXPECT_EQ(reason(R"({"id": 9, "op": "say_audio", "data": "QQ==", "path": "a.wav"})"),
            "9 say_audio: give \"path\" or \"data\", not both");
  EXPECT_EQ(reason(R"({"id": 9, "op": "say_audio"})"),
            "9 say_audio: \"path\" (a sound file) or \"data\" (its bytes, base64) is missing");
  EXPECT_EQ(reason(R"({"id": 10, "op": "look"})"),
            "10 look: give \"yaw\" and \"pitch\" (degrees), \"camera\": true or \"free\": true");
  EXPECT_EQ(reason(R"({"id": 10, "op": "look", "yaw": 120})"), "10 look: \"yaw\" must lie in -90..90");
  EXPECT_EQ(reason(R"({"id": 11, "op": "fap"})"), "11 fap: \"frames\" is missing");
  // Streams, sound in the message, gaze.
  const control::Parsed piece = control::parseLine(R"({"id": 12, "op": "say", "stream": true, "text": " and"})");
  ASSERT_TRUE(piece.message) << piece.error;
  EXPECT_TRUE(piece.message->stream);
  EXPECT_FALSE(piece.message->end);
  EXPECT_EQ(piece.message->text, " and");
  const control::Parsed last = control::parseLine(R"({"id": 12, "op": "say", "stream": true, "end": true})");
  ASSERT_TRUE(last.message) << last.error;
  EXPECT_TRUE(last.message->end);
  const control::Parsed data =
      control::parseLine(R"({"id": 13, "op": "say_audio", "data": "UklGRg", "visemes": true})");
  ASSERT_TRUE(data.message) << data.error;
  EXPECT_EQ(data.message->data, "UklGRg");
  EXPECT_TRUE(data.message->visemes);
  const control::Parsed look = control::parseLine(R"({"id": 14, "op": "look", "yaw": -20, "pitch": 5})");
  ASSERT_TRUE(look.message) << look.error;
  EXPECT_EQ(look.message->yaw, -20);
  EXPECT_EQ(look.message->pitch, 5);
  EXPECT_EQ(control::visemeEvent("1", 10, "A", 0.25),
            R"({"event":"viseme","id":1,"name":"A","time":0.25,"viseme":10})");
  const std::string huge(control::kMaxLine + 1, 'x');
  EXPECT_EQ(reason(huge), "null the line is 65537 bytes; at most 65536");
  const std::string longOp = R"({"id": 8, "op": ")" + std::string(500, 'q') + R"("})";
  EXPECT_NE(reason(longOp).find("... (500 bytes)"), std::string::npos);

  EXPECT_EQ(control::event("ok", "7"), R"({"event":"ok","id":7})");
  EXPECT_EQ(control::errorEvent("\"a\"", "no"), R"({"event":"error","id":"a","reason":"no"})");
  EXPECT_EQ(control::wordEvent("1", 2, 0.5), R"({"event":"word","id":1,"index":2,"time":0.5})");
}

namespace {

int connectTo(const fs::path& path) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::strncpy(a.sun_path, path.c_str(), sizeof a.sun_path - 1);
  EXPECT_EQ(::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a), 0) << std::strerror(errno);
  return fd;
}

void write(int fd, const std::string& text) { ASSERT_EQ(::write(fd, text.data(), text.size()), ssize_t(text.size())); }

std::string readLine(int fd) {
  std::string line;
  char c = 0;
  while (::read(fd, &c, 1) == 1 && c != '\n') line += c;
  return line;
}

// What the channel hands over until `count` have come, or nothing more for
// half a second once something came (at most five seconds).
std::vector<control::Incoming> takeSome(control::Channel& channel, size_t count) {
  std::vector<control::Incoming> all;
  int quiet = 0;
  for (int i = 0; i < 500 && all.size() < count && !(all.size() && quiet > 50); ++i) {
    std::vector<control::Incoming> now = channel.take();
    quiet = now.empty() ? quiet + 1 : 0;
    for (control::Incoming& in : now) all.push_back(std::move(in));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return all;
}

}  // namespace

TEST(ControlChannel, CarriesTwoClientsOnAUnixSocketWithinItsLimits) {
  const fs::path dir = fs::temp_directory_path() / ("facestyler_control_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / "c.sock";
  control::ChannelOptions options;
  options.spec = "unix:" + path.string();
  options.messagesPerSecond = 20;
  {
    control::Channel channel(options);
    struct stat st {};
    ASSERT_EQ(::stat(path.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
    const int a = connectTo(path), b = connectTo(path);
    write(a, R"({"id": 1, "op": "say", "text": "from a"})"
             "\n");
    write(b, R"({"id": 1, "op": "stop"})"
             "\n");
    write(a, std::string(control::kMaxLine + 10, 'x') + "\n" +
                 R"({"id": 2, "op": "quit"})"
                 "\r\n");
    write(b, R"({"id": 2, "op": "sa)");  // b leaves mid-line
    ::close(b);
    std::vector<control::Incoming> got = takeSome(channel, 4);
    ASSERT_EQ(got.size(), 4u);
    std::vector<std::string> seen;
    int clientA = 0;
    for (const control::Incoming& in : got) {
      if (in.message && in.message->op == control::Op::Say) clientA = in.client;
      seen.push_back(in.message ? std::string(control::nameOf(in.message->op)) : "error: " + in.error);
    }
    // Per client, in the order sent: a's say, its over-long line, its quit; b's stop.
    std::vector<std::string> fromA;
    for (const control::Incoming& in : got)
      if (in.client == clientA) fromA.push_back(in.message ? std::string(control::nameOf(in.message->op)) : in.error);
    ASSERT_EQ(fromA.size(), 3u);
    EXPECT_EQ(fromA[0], "say");
    EXPECT_EQ(fromA[1], "a line over 65536 bytes was dropped");
    EXPECT_EQ(fromA[2], "quit");
    channel.send(clientA, control::event("ok", "1"));
    EXPECT_EQ(readLine(a), R"({"event":"ok","id":1})");

    // A flood: 100 at once at 20 a second (bursts of 40): the rest answered here as too many.
    std::string flood;
    for (int k = 0; k < 100; ++k)
      flood += R"({"id": )" + std::to_string(100 + k) +
               R"(, "op": "stop"})"
               "\n";
    write(a, flood);
    const std::vector<control::Incoming> passed = takeSome(channel, 100);
    int refused = 0;
    for (int k = 0; k < 100 - int(passed.size()); ++k) {
      const std::string line = readLine(a);
      refused += line.find("too many messages: at most 20 a second") != std::string::npos;
    }
    EXPECT_GE(passed.size(), 35u);
    EXPECT_LE(passed.size(), 45u);
    EXPECT_EQ(refused, 100 - int(passed.size()));
    ::close(a);

    // Events for a client that went away without reading them: dropped, and no
    // SIGPIPE takes the program down.
    const int d = connectTo(path);
    write(d, R"({"id": 1, "op": "stop"})"
             "\n");
    const std::vector<control::Incoming> fromD = takeSome(channel, 1);
    ASSERT_EQ(fromD.size(), 1u);
    for (int k = 0; k < 45; ++k) channel.send(fromD[0].client, std::string(20000, 'x'));  // more than it holds
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ::close(d);  // with ~700 kB still to write to it
    for (int k = 0; k < 5; ++k) channel.send(fromD[0].client, std::string(20000, 'x'));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const int e = connectTo(path);  // and the channel still serves
    write(e, R"({"id": 2, "op": "quit"})"
             "\n");
    EXPECT_EQ(takeSome(channel, 1).size(), 1u);
    ::close(e);
  }
  EXPECT_FALSE(fs::exists(path)) << "the socket was left behind";
  fs::remove_all(dir);
}

TEST(ControlChannel, RefusesWhatItShouldNotListenOn) {
  const auto refused = [](const std::string& spec) {
    control::ChannelOptions options;
    options.spec = spec;
    std::string message;
    EXPECT_EQ(errorKindOf([&] { control::Channel c(options); }, &message), ErrorKind::InvalidInput) << spec;
    return message;
  };
  EXPECT_EQ(refused("udp:1"), "control channel 'udp:1': give stdin, unix:PATH or tcp:127.0.0.1:PORT");
  EXPECT_EQ(refused("tcp:0.0.0.0:0"),
            "control channel 'tcp:0.0.0.0:0': listens only on a loopback address "
            "(127.0.0.1, ::1) unless remote clients are allowed");
  EXPECT_EQ(refused("tcp:127.0.0.1:99999"), "control channel 'tcp:127.0.0.1:99999': the port must be 0..65535");
  EXPECT_NE(refused("unix:" + std::string(200, 'p')).find("a socket path of 1 to"), std::string::npos);
}
