#include "speech_session.h"

#include "speech/recorded_speech.h"

#include <cstdio>

#include <chrono>
#include <cmath>

namespace facestyler::viewer {

namespace {
constexpr double kIdleSeconds = 60.0;  // looped
}

SpeechSession::SpeechSession(SpeechOptions voice, SpeechAnimationOptions animation)
    : voice_(std::move(voice)), animation_(animation), idle_(speechFapStream({}, kIdleSeconds, animation)) {}

void SpeechSession::say(std::string text, std::string recording) {
  job_ = std::async(std::launch::async, [text = std::move(text), recording = std::move(recording), voice = voice_,
                                         animation = animation_] {
    Line line;
    if (recording.empty()) {
      line.speech = synthesize(text, voice);
    } else {
      RecordingOptions options;
      options.voice = voice;
      options.note = [](const std::string& n) { std::fprintf(stderr, "facestyler-viewer: note: %s\n", n.c_str()); };
      line.speech = speechFromRecording(recording, text, options);
    }
    line.stream = speechFapStream(visemeTrack(line.speech), line.speech.seconds(), animation);
    return line;
  });
}

bool SpeechSession::startIfReady(const std::function<void(const std::string&)>& note) {
  if (!job_.valid() || job_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return false;
  Line line = job_.get();  // rethrows a failed synthesis
  if (!audio_) {
    audio_ = std::make_unique<AudioOutput>(line.speech.sampleRate);
    if (!audio_->available() && note) note(audio_->unavailableReason() + "; speaking silently");
  }
  current_ = std::move(line.stream);
  audio_->play(std::move(line.speech.samples));
  ++lines_;
  return true;
}

bool SpeechSession::speaking() const { return current_ && audio_ && !audio_->finished(); }

const FapStream& SpeechSession::stream() const { return speaking() ? *current_ : idle_; }

size_t SpeechSession::frame(double idleSeconds) const {
  if (speaking()) {
    const auto f = size_t(std::floor(audio_->position() * current_->fps));
    return std::min(f, current_->frames.size() - 1);
  }
  return size_t(std::fmod(std::max(idleSeconds, 0.0), kIdleSeconds) * idle_.fps) % idle_.frames.size();
}

}  // namespace facestyler::viewer
