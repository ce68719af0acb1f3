#include "control_session.h"

#include "core/error.h"
#include "playback.h"
#include "render/talking_head.h"
#include "speech/speech_animation.h"

#include <cmath>
#include <numbers>

namespace facestyler::viewer {

ControlSession::ControlSession(control::ChannelOptions options) : channel_(std::move(options)) {}

std::string ControlSession::tagFor(int client, const std::string& id) {
  std::string tag = std::to_string(nextTag_++);
  tags_[tag] = {client, id};
  return tag;
}

void ControlSession::act(int client, const control::Message& m, Playback& playback, TalkingHead& scene) {
  using control::Op;
  const auto ok = [&] { channel_.send(client, control::event("ok", m.id)); };
  const auto refuse = [&](const std::string& why) {
    channel_.send(client, control::errorEvent(m.id, std::string(control::nameOf(m.op)) + ": " + why));
  };
  switch (m.op) {
    case Op::Say:
    case Op::SayAudio: {
      LineRequest line;
      line.text = m.text;
      line.recording = m.path;
      line.voice = m.voice;
      line.rate = m.rate;
      if (!m.emotion.empty()) {
        try {
          line.emotion = parseEmotion(m.emotion);
        } catch (const Error& e) {
          refuse(e.what());
          return;
        }
      }
      if (m.interrupt) playback.speech().interrupt();
      line.tag = tagFor(client, m.id);
      ok();
      playback.say(std::move(line));
      return;
    }
    case Op::Stop:
      ok();
      playback.speech().interrupt();
      return;
    case Op::Emotion: {
      try {
        Emotion e = parseEmotion(m.emotion);
        e.intensity = m.intensity;
        playback.speech().setEmotion(e);
      } catch (const Error& e) {
        refuse(e.what());
        return;
      }
      ok();
      return;
    }
    case Op::Camera: {
      OrbitCamera& camera = scene.camera();
      camera.yaw = float(m.yaw * std::numbers::pi / 180.0);
      camera.pitch = float(m.pitch * std::numbers::pi / 180.0);
      ok();
      return;
    }
    case Op::Environment: try { scene.environment().load(m.path);
      } catch (const Error& e) {
        refuse(e.what());
        return;
      }
      ok();
      return;
    case Op::Quit:
      ok();
      quit_ = true;
      return;
    case Op::Look: refuse("not supported yet: the head's gaze follows its own idle motion"); return;
    case Op::Fap: refuse("not supported yet: play a FAP file with --fap"); return;
    case Op::Auth: ok(); return;  // (the channel answers these itself)
  }
}

bool ControlSession::poll(Playback& playback, TalkingHead& scene) {
  const bool closed = channel_.inputClosed();  // first: what arrived before it closed is taken below
  for (const control::Incoming& in : channel_.take()) {
    if (in.message) act(in.client, *in.message, playback, scene);
    else
      channel_.send(in.client, control::errorEvent(in.id, in.error));
  }
  for (const LineEvent& e : playback.speech().takeEvents()) {
    const auto it = tags_.find(e.tag);
    if (it == tags_.end()) continue;
    const auto& [client, id] = it->second;
    switch (e.kind) {
      case LineEvent::Kind::Started: channel_.send(client, control::event("started", id)); break;
      case LineEvent::Kind::Word: channel_.send(client, control::wordEvent(id, e.word, e.seconds)); break;
      case LineEvent::Kind::Finished: channel_.send(client, control::event("finished", id)); break;
      case LineEvent::Kind::Interrupted: channel_.send(client, control::event("interrupted", id)); break;
      case LineEvent::Kind::Failed: channel_.send(client, control::errorEvent(id, e.reason)); break;
    }
    if (e.kind != LineEvent::Kind::Started && e.kind != LineEvent::Kind::Word) tags_.erase(it);
  }
  return !quit_ && !closed;
}

}  // namespace facestyler::viewer
