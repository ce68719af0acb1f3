// What the head plays: a FAP file (or the built-in talking stream) on its own
// clock, with pause, steps, speed and loop; or, once a line is said, the
// speech session on the audio clock (idle blinks between lines). One call a
// frame gives the FAP values to show.
#pragma once

#include "fap/fap_file.h"
#include "fap/high_level.h"
#include "pipeline/fap_clock.h"
#include "pipeline/headless_player.h"
#include "live/live_head.h"
#include "render/talking_head.h"

#include <chrono>
#include <optional>
#include <string>

namespace facestyler::viewer {

struct Actions;

class Playback {
public:
  Playback(FapStream stream, double speed, live::SpeechSession speech);

  void say(const std::string& line, const std::string& recording = {});  // switches to speech for good
  void say(live::LineRequest line);                                      // likewise
  void listen() { speechMode_ = true; }  // the idle head (blinks, sway) until a line comes
  // Speech once any line was asked for (here or through live()), else the FAP file.
  bool speechMode() const { return speechMode_ || live_.speech().pending() || live_.speech().linesSpoken(); }
  void apply(const Actions& actions);  // pause, step, speed, loop (the FAP file's clock)
  void advance(double wallSeconds);    // since the last call
  // The values for the frame about to be drawn: the FAP file's or the speech
  // session's, then the FAP frames sent, then the gaze (`camera` is where it
  // looks in "look at the camera").
  const FapValues& values(double secondsSinceStart, const OrbitCamera& camera);
  // After a frame is presented: starts a line's sound once it is ready (its
  // sound waits for the head to be on screen). Notes go to `note`; a failed
  // --say line (the first) rethrows its Error, a typed one is a note.
  void afterPresent(const std::function<void(const std::string&)>& note, bool firstLineMustWork);
  bool speechDone() const { return speech().linesSpoken() && !speech().pending() && !speech().speaking(); }

  std::string status() const;  // for the title bar
  const FapStream& stream() const { return stream_; }
  const live::SpeechSession& speech() const { return live_.speech(); }
  live::SpeechSession& speech() { return live_.speech(); }
  live::LiveHead& live() { return live_; }
  std::optional<double> firstAudioSeconds() const { return firstAudio_; }  // since the process started
  size_t lastLineFrames() const { return lineFrames_; }
  size_t lastLineFrameShown() const { return lastLineFrame_; }
  size_t lastLineSamples() const { return lineSamples_; }

private:
  const FapValues& speechValues(double secondsSinceStart);

  FapStream stream_;
  FapClock clock_;
  FapSequencer sequencer_;
  live::LiveHead live_;
  FapValues out_{};
  bool speechMode_ = false;
  size_t shownLine_ = 0;  // the line last shown (its number), 0 the idle head
  std::optional<double> firstAudio_;
  size_t lineFrames_ = 0, lastLineFrame_ = 0;  // the last line's length and the furthest frame of it shown
  size_t lineSamples_ = 0;                     // and its sound
};

// When the process started (start-up times are measured from it).
std::chrono::steady_clock::time_point processStart();

}  // namespace facestyler::viewer
