// The control channel's protocol (docs/control.md): one JSON object a line,
// each message with an "id" (a number or a string, echoed in every event that
// answers it) and an "op"; events are objects with an "event" and that "id".
// This file only reads messages and writes events; the channel
// (control/channel.h) carries them, a program acts on them.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace facestyler::control {

inline constexpr size_t kMaxLine = 64 * 1024;  // bytes a message, newline excluded

enum class Op { Auth, Say, SayAudio, Stop, Emotion, Look, Fap, Camera, Environment, Quit };
std::string_view nameOf(Op op);

struct Message {
  std::string id;  // as JSON: 7, "a-7"
  Op op = Op::Say;
  std::string text;           // say: what to say (a stream: this piece); say_audio: the transcript ("" none)
  std::string voice;          // say, say_audio: "" the program's own
  int rate = 0;               // say: words a minute, 0 the program's own
  std::string emotion;        // say: the line's emotion; emotion: its name
  bool interrupt = false;     // say, say_audio: "mode": "interrupt" (else "queue")
  bool stream = false;        // say, say_audio: one piece of a line; more come with the same id
  bool end = false;           // say, say_audio with stream: the line's last piece
  bool visemes = false;       // say, say_audio: send a viseme event at each change of mouth shape
  std::string path;           // say_audio: the recording; environment: the photo
  std::string data;           // say_audio: the recording's bytes, base64 (instead of path)
  double intensity = 1.0;     // emotion: 0..1
  double fade = 0.3;          // emotion: seconds
  double yaw = 0, pitch = 0;  // look: degrees (+yaw: the head's left); camera: the view's orbit
  bool atCamera = false;      // look: "camera": true, follow the camera (yaw and pitch ignored)
  bool lookFree = false;      // look: "free": true, back to the head's own idle gaze
  std::string token;          // auth
  std::string fap;            // fap: frames in the FAP file's syntax
};

// A line read: the message, or why not (with the message's id where it had
// one, else "null").
struct Parsed {
  std::optional<Message> message;
  std::string id = "null";
  std::string error;
};
Parsed parseLine(std::string_view line);

// Event lines (no newline). `id` as Message::id.
std::string event(std::string_view name, std::string_view id);
std::string errorEvent(std::string_view id, std::string_view reason);
std::string wordEvent(std::string_view id, size_t index, double seconds);
std::string visemeEvent(std::string_view id, int viseme, std::string_view name, double seconds);

}  // namespace facestyler::control
