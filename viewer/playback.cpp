#include "playback.h"

#include "controls.h"
#include "core/error.h"

#include <algorithm>
#include <cstdio>

namespace facestyler::viewer {

namespace {
const auto startedAt = std::chrono::steady_clock::now();
}

std::chrono::steady_clock::time_point processStart() { return startedAt; }

Playback::Playback(FapStream stream, double speed, SpeechSession speech)
    : stream_(std::move(stream)),
      clock_(stream_.fps, stream_.frames.size()),
      sequencer_(stream_),
      speech_(std::move(speech)) {
  clock_.setSpeed(speed);
}

void Playback::say(const std::string& line, const std::string& recording) {
  speech_.say(line, recording);
  speechMode_ = true;
}

void Playback::say(LineRequest line) {
  speech_.say(std::move(line));
  speechMode_ = true;
}

void Playback::apply(const Actions& a) {
  if (a.togglePause) clock_.setPaused(!clock_.paused());
  if (a.step) clock_.step(a.step);
  if (a.speedFactor != 1.0) clock_.setSpeed(clock_.speed() * a.speedFactor);
  if (a.toggleLoop) clock_.setLoop(!clock_.loop());  // off: stops on the last frame
}

void Playback::advance(double wallSeconds) { clock_.advance(wallSeconds); }

const FapValues& Playback::values(double secondsSinceStart) {
  if (!speechMode_) return sequencer_.values(clock_.frame());
  // The frame of the sample being heard.
  const FapStream& line = speech_.stream();
  // A new stream, or the next line in the same place (queued lines follow each other directly).
  const size_t lineNumber = speech_.speaking() ? speech_.linesSpoken() : 0;  // 0: the idle head
  if (&line != speechStream_ || lineNumber != shownLine_) {
    speechSequencer_.emplace(line);
    speechStream_ = &line;
    if (lineNumber != 0 && lineNumber != shownLine_) lastLineFrame_ = 0;  // counted afresh for each line
    shownLine_ = lineNumber;
  }
  const size_t shown = speech_.frame(secondsSinceStart);
  if (speech_.speaking()) lineFrames_ = line.frames.size(), lastLineFrame_ = std::max(lastLineFrame_, shown);
  return speechSequencer_->values(shown);
}

void Playback::afterPresent(const std::function<void(const std::string&)>& note, bool firstLineMustWork) {
  try {
    if (speech_.startIfReady(note) && !firstAudio_)
      firstAudio_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - startedAt).count();
  } catch (const Error& e) {
    if (!speech_.linesSpoken() && firstLineMustWork) throw;  // --say itself is wrong: say so and quit
    note(std::string("cannot say that: ") + e.what());       // a typed line: the viewer goes on
  }
}

std::string Playback::status() const {
  char text[96];
  if (speechMode_)
    std::snprintf(text, sizeof text, "%s",
                  speech_.pending()    ? "thinking..."
                  : speech_.speaking() ? "speaking"
                                       : "listening (Enter to type a line)");
  else
    std::snprintf(text, sizeof text, "frame %zu/%zu%s - speed %.2fx", clock_.frame(), stream_.frames.size(),
                  clock_.paused() ? " (paused)" : "", clock_.speed());
  return text;
}

}  // namespace facestyler::viewer
