// What the viewer says: each line is synthesised on a worker thread (the
// window stays live), then its sound starts on the audio output and its FAP
// stream plays on the head at the frame of the sample being heard (the audio
// clock, not the frame clock). Between lines the head idles: blinks and a
// slow sway. With no audio device it speaks silently on the wall clock.
#pragma once

#include "audio_output.h"
#include "fap/fap_file.h"
#include "speech/speech_animation.h"
#include "speech/synthesis.h"

#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>

namespace facestyler::viewer {

class SpeechSession {
public:
  SpeechSession(SpeechOptions voice, SpeechAnimationOptions animation);

  // Says `text`; with `recording`, plays that file instead, the text its
  // transcript (or none), its phonemes found by speechFromRecording.
  void say(std::string text, std::string recording = {});
  bool pending() const { return job_.valid(); }
  // Once the line being synthesised is ready: opens the audio output on the
  // first line (`note` says once if there is none), starts the line's sound,
  // returns true. A failed synthesis (an unknown voice) throws its Error here.
  bool startIfReady(const std::function<void(const std::string&)>& note);
  bool speaking() const;
  // The stream to play now and its frame: the line at the audio clock while
  // it speaks, else the idle stream at `idleSeconds`.
  const FapStream& stream() const;
  size_t frame(double idleSeconds) const;
  size_t linesSpoken() const { return lines_; }
  const AudioOutput* audio() const { return audio_.get(); }

private:
  struct Line {
    Speech speech;
    FapStream stream;
  };
  SpeechOptions voice_;
  SpeechAnimationOptions animation_;
  FapStream idle_;
  std::optional<FapStream> current_;
  std::future<Line> job_;
  std::unique_ptr<AudioOutput> audio_;
  size_t lines_ = 0;
};

}  // namespace facestyler::viewer
