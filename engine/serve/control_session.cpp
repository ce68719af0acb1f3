#include "serve/control_session.h"

#include "core/error.h"
#include "fap/high_level.h"
#include "media/base64.h"
#include "live/live_head.h"
#include "render/talking_head.h"
#include "speech/speech_animation.h"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>

namespace facestyler::serve {

ControlSession::ControlSession(control::ChannelOptions options) : channel_(std::move(options)) {}

ControlSession::~ControlSession() {
  if (soundDir_.empty()) return;
  std::error_code ec;
  std::filesystem::remove_all(soundDir_, ec);
}

std::string ControlSession::tagFor(int client, const std::string& id) {
  std::string tag = std::to_string(nextTag_++);
  tags_[tag] = {client, id};
  return tag;
}

std::pair<std::string, std::shared_ptr<void>> ControlSession::soundFile(const std::string& base64,
                                                                        const std::string& id) {
  std::vector<uint8_t> bytes = decodeBase64(base64, "say_audio " + id + ": \"data\"");
  if (*soundBytes_ + bytes.size() > kMaxSoundBytes)
    throw Error(ErrorKind::Limit, "sound sent in messages and not yet played is over " +
                                      std::to_string(kMaxSoundBytes >> 20) + " MiB; wait for it to play");
  if (soundDir_.empty()) {
    std::string pattern = (std::filesystem::temp_directory_path() / "facestyler-control-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw Error(ErrorKind::Io, "cannot make a private folder for sent sound");
    soundDir_ = pattern;
  }
  const std::filesystem::path path = soundDir_ / ("sound-" + std::to_string(soundFiles_++));
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    if (!out) throw Error(ErrorKind::Io, path.string() + ": cannot be written");
  }
  *soundBytes_ += bytes.size();
  auto counter = soundBytes_;
  const size_t size = bytes.size();
  std::shared_ptr<void> keep(nullptr, [path, counter, size](void*) {
    std::error_code ec;
    std::filesystem::remove(path, ec);
    *counter -= size;
  });
  return {path.string(), std::move(keep)};
}

void ControlSession::say(const control::Incoming& in, live::LiveHead& head) {
  const int client = in.client;
  const control::Message& m = *in.message;
  live::SpeechSession& speech = head.speech();
  const auto refuse = [&](const std::string& why) {
    channel_.send(client, control::errorEvent(m.id, std::string(control::nameOf(m.op)) + ": " + why));
  };
  if (speech.waitingText() + m.text.size() > kMaxWaitingText || speech.waitingSeconds() > kMaxWaitingSeconds)
    return refuse("too much speech waits (" + std::to_string(speech.waitingText()) + " bytes, ~" +
                  std::to_string(int(speech.waitingSeconds())) + " s; at most " + std::to_string(kMaxWaitingText) +
                  " bytes and " + std::to_string(int(kMaxWaitingSeconds)) + " s); wait for it or stop it");
  std::string recording = m.path;
  std::shared_ptr<void> keep;
  if (!m.data.empty()) {
    try {
      std::tie(recording, keep) = soundFile(m.data, m.id);
    } catch (const Error& e) {
      return refuse(e.what());
    }
  }
  // A piece of a line streaming: joins it.
  const auto key = std::make_pair(client, m.id);
  if (m.stream)
    if (const auto it = streams_.find(key); it != streams_.end() && speech.streaming(it->second)) {
      speech.append(it->second, m.text, recording, m.end, std::move(keep));
      if (m.end) streams_.erase(it);
      channel_.send(client, control::event("ok", m.id));
      return;
    }
  if (speech.waitingLines() >= kMaxWaitingLines)
    return refuse("too many lines wait (" + std::to_string(kMaxWaitingLines) + "); wait for them or stop them");
  live::LineRequest line;
  line.text = m.text;
  line.recording = recording;
  line.keep = std::move(keep);
  line.voice = m.voice;
  line.rate = m.rate;
  line.stream = m.stream && !m.end;
  line.visemes = m.visemes;
  if (!m.emotion.empty()) {
    try {
      line.emotion = parseEmotion(m.emotion);
    } catch (const Error& e) {
      return refuse(e.what());
    }
  }
  if (m.interrupt) speech.interrupt();
  line.tag = tagFor(client, m.id);
  arrived_[line.tag] = in.arrived;
  if (line.stream) streams_[key] = line.tag;
  channel_.send(client, control::event("ok", m.id));
  speech.say(std::move(line));
}

void ControlSession::act(const control::Incoming& in, live::LiveHead& head, TalkingHead& scene, double seconds) {
  const int client = in.client;
  const control::Message& m = *in.message;
  using control::Op;
  const auto ok = [&] { channel_.send(client, control::event("ok", m.id)); };
  const auto refuse = [&](const std::string& why) {
    channel_.send(client, control::errorEvent(m.id, std::string(control::nameOf(m.op)) + ": " + why));
  };
  // Does it; answered ok, or refused with the Error it threw (false then).
  const auto attempt = [&](const auto& action) {
    try {
      action();
    } catch (const Error& e) {
      refuse(e.what());
      return false;
    }
    ok();
    return true;
  };
  switch (m.op) {
    case Op::Say:
    case Op::SayAudio: say(in, head); return;
    case Op::Stop:
      ok();
      if (head.speech().speaking()) {
        stopToScreen_.push_back(in.arrived);
        head.speech().interrupt();
        const double latency = head.speech().sink() ? head.speech().sink()->latency() : 0.0;
        times_.stopToSilence.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - in.arrived).count() + latency);
      } else {
        head.speech().interrupt();
      }
      return;
    case Op::Emotion:
      attempt([&] {
        Emotion e = parseEmotion(m.emotion);
        e.intensity = m.intensity;
        head.speech().setEmotion(e, m.fade);
      });
      return;
    case Op::Look:
      if (m.lookFree) head.gaze().look(live::Gaze::Mode::Idle);
      else if (m.atCamera)
        head.gaze().look(live::Gaze::Mode::Camera);
      else
        head.gaze().look(live::Gaze::Mode::Fixed, m.yaw, m.pitch);
      ok();
      return;
    case Op::Fap: {
      const std::string tag = tagFor(client, m.id);
      if (!attempt([&] { head.feed().push(m.fap, "fap " + m.id, tag, seconds); })) tags_.erase(tag);
      return;
    }
    case Op::Camera: {
      OrbitCamera& camera = scene.camera();
      camera.yaw = float(m.yaw * std::numbers::pi / 180.0);
      camera.pitch = float(m.pitch * std::numbers::pi / 180.0);
      ok();
      return;
    }
    case Op::Environment: attempt([&] { scene.environment().load(m.path); }); return;
    case Op::Quit:
      ok();
      quit_ = true;
      return;
    case Op::Auth: ok(); return;  // (the channel answers these itself)
  }
}

bool ControlSession::poll(live::LiveHead& head, TalkingHead& scene, double seconds) {
  const bool closed = channel_.inputClosed();  // first: what arrived before it closed is taken below
  for (const control::Incoming& in : channel_.take()) {
    if (in.message) act(in, head, scene, seconds);
    else
      channel_.send(in.client, control::errorEvent(in.id, in.error));
  }
  using Kind = live::LineEvent::Kind;
  for (const live::LineEvent& e : head.speech().takeEvents()) {
    const auto it = tags_.find(e.tag);
    if (it == tags_.end()) continue;
    const auto& [client, id] = it->second;
    switch (e.kind) {
      case Kind::Started:
        channel_.send(client, control::event("started", id));
        if (const auto a = arrived_.find(e.tag); a != arrived_.end()) {
          const double latency = head.speech().sink() ? head.speech().sink()->latency() : 0.0;
          times_.sayToSound.push_back(std::chrono::duration<double>(e.at - a->second).count() + latency);
          toScreen_.push_back(a->second);
        }
        break;
      case Kind::Word: channel_.send(client, control::wordEvent(id, e.index, e.seconds)); break;
      case Kind::Viseme:
        channel_.send(client, control::visemeEvent(id, int(e.index), visemeName(int(e.index)), e.seconds));
        break;
      case Kind::Finished: channel_.send(client, control::event("finished", id)); break;
      case Kind::Interrupted: channel_.send(client, control::event("interrupted", id)); break;
      case Kind::Failed: channel_.send(client, control::errorEvent(id, e.reason)); break;
    }
    if (e.kind == Kind::Finished || e.kind == Kind::Interrupted || e.kind == Kind::Failed) {
      std::erase_if(streams_, [&](const auto& s) { return s.second == e.tag; });
      arrived_.erase(e.tag);
      tags_.erase(it);
    }
  }
  for (const std::string& tag : head.feed().takeFinished()) {
    const auto it = tags_.find(tag);
    if (it == tags_.end()) continue;
    channel_.send(it->second.first, control::event("finished", it->second.second));
    tags_.erase(it);
  }
  return !quit_ && !closed;
}

void ControlSession::presented(std::chrono::steady_clock::time_point at) {
  for (const Time& t : toScreen_) times_.sayToScreen.push_back(std::chrono::duration<double>(at - t).count());
  for (const Time& t : stopToScreen_) {
    times_.stopToScreen.push_back(std::chrono::duration<double>(at - t).count());
    times_.stopFrames.push_back(lastPresented_ > t ? 2 : 1);  // a frame presented between its arrival and its poll
  }
  lastPresented_ = at;
  toScreen_.clear();
  stopToScreen_.clear();
}

}  // namespace facestyler::serve
