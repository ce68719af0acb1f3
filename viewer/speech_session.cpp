#include "speech_session.h"

#include "core/error.h"
#include "speech/recorded_speech.h"

#include <cstdio>

#include <chrono>
#include <cmath>

namespace facestyler::viewer {

namespace {
constexpr double kIdleSeconds = 60.0;  // looped

template <typename T>
bool ready(const std::future<T>& f) {
  return f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}
}  // namespace

SpeechSession::SpeechSession(SpeechOptions voice, SpeechAnimationOptions animation)
    : voice_(std::move(voice)), animation_(animation), idle_(speechFapStream({}, kIdleSeconds, animation)) {}

SpeechSession::~SpeechSession() = default;  // waits for any synthesis still running

void SpeechSession::say(std::string text, std::string recording) {
  LineRequest line;
  line.text = std::move(text);
  line.recording = std::move(recording);
  say(std::move(line));
}

void SpeechSession::say(LineRequest line) {
  queue_.push_back(std::move(line));
  if (!job_.valid()) startJob();
}

void SpeechSession::startJob() {
  LineRequest request = std::move(queue_.front());
  queue_.pop_front();
  jobTag_ = request.tag;
  SpeechOptions voice = voice_;
  if (!request.voice.empty()) voice.voice = request.voice;
  if (request.rate) voice.rate = request.rate;
  SpeechAnimationOptions animation = animation_;
  if (request.emotion) animation.emotion = *request.emotion;
  job_ = std::async(std::launch::async, [request = std::move(request), voice, animation] {
    Line line;
    if (request.recording.empty()) {
      line.speech = synthesize(request.text, voice);
    } else {
      RecordingOptions options;
      options.voice = voice;
      options.note = [](const std::string& n) { std::fprintf(stderr, "facestyler-viewer: note: %s\n", n.c_str()); };
      line.speech = speechFromRecording(request.recording, request.text, options);
    }
    line.stream = speechFapStream(visemeTrack(line.speech), line.speech.seconds(), animation);
    return line;
  });
}

void SpeechSession::report(LineEvent::Kind kind, const std::string& tag, std::string reason) {
  if (tag.empty()) return;
  LineEvent e{kind, tag};
  e.reason = std::move(reason);
  events_.push_back(std::move(e));
}

void SpeechSession::interrupt() {
  if (current_ && !currentReported_) report(LineEvent::Kind::Interrupted, currentTag_);
  currentReported_ = true;
  current_.reset();
  if (audio_) audio_->stop();
  if (job_.valid()) {
    report(LineEvent::Kind::Interrupted, jobTag_);
    abandoned_.push_back(std::move(job_));
  }
  for (const LineRequest& q : queue_) report(LineEvent::Kind::Interrupted, q.tag);
  queue_.clear();
}

void SpeechSession::setEmotion(Emotion emotion) {
  animation_.emotion = emotion;
  idle_ = speechFapStream({}, kIdleSeconds, animation_);
}

bool SpeechSession::startIfReady(const std::function<void(const std::string&)>& note) {
  std::erase_if(abandoned_, [](const std::future<Line>& f) { return ready(f); });
  if (current_ && audio_) {
    const double at = audio_->position();
    for (; nextWord_ < words_.size() && words_[nextWord_] <= at; ++nextWord_)
      if (!currentTag_.empty()) {
        LineEvent e{LineEvent::Kind::Word, currentTag_};
        e.word = nextWord_;
        e.seconds = words_[nextWord_];
        events_.push_back(std::move(e));
      }
    if (audio_->finished() && !currentReported_) {
      report(LineEvent::Kind::Finished, currentTag_);
      currentReported_ = true;
    }
  }
  if (!job_.valid() || speaking() || !ready(job_)) return false;
  const std::string tag = jobTag_;
  Line line;
  try {
    line = job_.get();  // rethrows a failed synthesis
  } catch (const Error& e) {
    if (!queue_.empty()) startJob();
    if (tag.empty()) throw;
    report(LineEvent::Kind::Failed, tag, e.what());
    return false;
  }
  if (!queue_.empty()) startJob();  // the next line is made while this one speaks
  if (!audio_) {
    audio_ = std::make_unique<AudioOutput>(line.speech.sampleRate);
    if (!audio_->available() && note) note(audio_->unavailableReason() + "; speaking silently");
  }
  words_.clear();
  for (int64_t w : line.speech.wordStarts) words_.push_back(double(w) / line.speech.sampleRate);
  nextWord_ = 0;
  current_ = std::move(line.stream);
  currentTag_ = tag;
  currentReported_ = false;
  audio_->play(std::move(line.speech.samples));
  report(LineEvent::Kind::Started, tag);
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

std::vector<LineEvent> SpeechSession::takeEvents() {
  std::vector<LineEvent> out;
  out.swap(events_);
  return out;
}

}  // namespace facestyler::viewer
