#include "playback.h"

#include "controls.h"
#include "core/error.h"

#include <algorithm>
#include <cstdio>
#include <numbers>

namespace facestyler::viewer {

namespace {
const auto startedAt = std::chrono::steady_clock::now();
}

std::chrono::steady_clock::time_point processStart() { return startedAt; }

Playback::Playback(FapStream stream, double speed, live::SpeechSession speech)
    : stream_(std::move(stream)),
      clock_(stream_.fps, stream_.frames.size()),
      sequencer_(stream_),
      live_(std::move(speech)) {
  clock_.setSpeed(speed);
}

void Playback::say(const std::string& line, const std::string& recording) {
  live::LineRequest request;
  request.text = line;
  request.recording = recording;
  say(std::move(request));
}

void Playback::say(live::LineRequest line) {
  speech().say(std::move(line));
  speechMode_ = true;
}

void Playback::apply(const Actions& a) {
  if (a.togglePause) clock_.setPaused(!clock_.paused());
  if (a.step) clock_.step(a.step);
  if (a.speedFactor != 1.0) clock_.setSpeed(clock_.speed() * a.speedFactor);
  if (a.toggleLoop) clock_.setLoop(!clock_.loop());  // off: stops on the last frame
}

void Playback::advance(double wallSeconds) { clock_.advance(wallSeconds); }

const FapValues& Playback::values(double secondsSinceStart, const OrbitCamera& camera) {
  out_ = speechMode() ? speechValues(secondsSinceStart) : sequencer_.values(clock_.frame());
  constexpr double kDegrees = 180.0 / std::numbers::pi;
  live_.over(out_, secondsSinceStart, camera.yaw * kDegrees, camera.pitch * kDegrees);
  return out_;
}

const FapValues& Playback::speechValues(double secondsSinceStart) {
  // The frame of the sample being heard (the idle head between lines).
  const FapValues& v = speech().values(secondsSinceStart);
  const size_t lineNumber = speech().speaking() ? speech().linesSpoken() : 0;  // 0: the idle head
  if (lineNumber != 0 && lineNumber != shownLine_) lastLineFrame_ = 0;         // counted afresh for each line
  shownLine_ = lineNumber;
  if (lineNumber) {
    lineFrames_ = speech().lineFrames();
    lineSamples_ = speech().lineSamples();
    lastLineFrame_ = std::max(lastLineFrame_, speech().lineFrame());
  }
  return v;
}

void Playback::afterPresent(const std::function<void(const std::string&)>& note, bool firstLineMustWork) {
  try {
    if (speech().update(note) && !firstAudio_)
      firstAudio_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - startedAt).count();
  } catch (const Error& e) {
    if (!speech().linesSpoken() && firstLineMustWork) throw;  // --say itself is wrong: say so and quit
    note(std::string("cannot say that: ") + e.what());        // a typed line: the viewer goes on
  }
}

std::string Playback::status() const {
  char text[96];
  if (speechMode())
    std::snprintf(text, sizeof text, "%s",
                  speech().pending()    ? "thinking..."
                  : speech().speaking() ? "speaking"
                                        : "listening (Enter to type a line)");
  else
    std::snprintf(text, sizeof text, "frame %zu/%zu%s - speed %.2fx", clock_.frame(), stream_.frames.size(),
                  clock_.paused() ? " (paused)" : "", clock_.speed());
  return text;
}

}  // namespace facestyler::viewer
