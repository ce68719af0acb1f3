// What the viewer says: each line is synthesised on a worker thread (the
// window stays live), then its sound starts on the audio output and its FAP
// stream plays on the head at the frame of the sample being heard (the audio
// clock, not the frame clock). Lines queue: the next is synthesised while one
// speaks and starts when it ends. Between lines the head idles: blinks and a
// slow sway. With no audio device it speaks silently on the wall clock.
// Lines with a tag (the control channel's) report when they start, reach each
// word, finish, are interrupted or fail.
#pragma once

#include "audio_output.h"
#include "fap/fap_file.h"
#include "speech/speech_animation.h"
#include "speech/synthesis.h"

#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace facestyler::viewer {

struct LineRequest {
  std::string text;       // what to say, or the recording's transcript ("" none)
  std::string recording;  // a file to play instead of synthesis
  std::string voice;      // "" the session's
  int rate = 0;           // 0 the session's
  std::optional<Emotion> emotion;
  std::string tag;  // "" reports nothing
};

struct LineEvent {
  enum class Kind { Started, Word, Finished, Interrupted, Failed } kind;
  std::string tag;
  size_t word = 0;     // Word: its index
  double seconds = 0;  // Word: its start in the line
  std::string reason;  // Failed
};

class SpeechSession {
public:
  SpeechSession(SpeechOptions voice, SpeechAnimationOptions animation);
  SpeechSession(SpeechSession&&) = default;
  ~SpeechSession();

  // Says `text`; with `recording`, plays that file instead, the text its
  // transcript (or none), its phonemes found by speechFromRecording.
  void say(std::string text, std::string recording = {});
  void say(LineRequest line);  // after what is said and queued now
  // Cuts the sound and the mouth now; what was queued or being made is dropped.
  void interrupt();
  void setEmotion(Emotion emotion);  // for the lines made from now on, and the idle head
  bool pending() const { return job_.valid() || !queue_.empty(); }
  // Once a frame, after it is presented: reports the line that ended and the
  // words reached; once the next line is ready and nothing speaks, opens the
  // audio output on the first line (`note` says once if there is none),
  // starts the line's sound, returns true. A failed synthesis (an unknown
  // voice) throws its Error here for an untagged line, and is a Failed event
  // for a tagged one.
  bool startIfReady(const std::function<void(const std::string&)>& note);
  bool speaking() const;
  // The stream to play now and its frame: the line at the audio clock while
  // it speaks, else the idle stream at `idleSeconds`.
  const FapStream& stream() const;
  size_t frame(double idleSeconds) const;
  size_t linesSpoken() const { return lines_; }
  const AudioOutput* audio() const { return audio_.get(); }
  std::vector<LineEvent> takeEvents();

private:
  struct Line {
    Speech speech;
    FapStream stream;
  };
  void startJob();
  void report(LineEvent::Kind kind, const std::string& tag, std::string reason = {});

  SpeechOptions voice_;
  SpeechAnimationOptions animation_;
  FapStream idle_;
  std::optional<FapStream> current_;
  std::string currentTag_, jobTag_;
  std::vector<double> words_;  // the current line's word starts, seconds
  size_t nextWord_ = 0;
  bool currentReported_ = true;  // its end reported (or nothing to report)
  std::future<Line> job_;
  std::vector<std::future<Line>> abandoned_;  // interrupted synthesis, left to finish
  std::deque<LineRequest> queue_;
  std::unique_ptr<AudioOutput> audio_;
  std::vector<LineEvent> events_;
  size_t lines_ = 0;
};

}  // namespace facestyler::viewer
