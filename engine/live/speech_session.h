// What a live head says: lines, and lines that arrive in pieces, synthesised
// on a worker thread (the caller's frames go on) and played on an audio sink
// whose clock the mouth follows. Lines queue: the next is made while one
// speaks and starts when it ends. A line is made a sentence at a time, and a
// streamed one a phrase at a time as its text arrives (live/phrases.h); each
// piece joins the sound already playing without a break, so the first words
// are heard before the last are written. Between lines the head idles
// (blinks, a slow sway). A cut line's mouth closes over 150 ms, not at once.
// Lines with a tag (the control channel's) report when they start, reach
// each word (and each viseme, if asked), finish, are interrupted or fail.
#pragma once

#include "fap/fap_file.h"
#include "fap/high_level.h"
#include "live/audio_sink.h"
#include "speech/speech_animation.h"
#include "speech/synthesis.h"

#include <chrono>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace facestyler::live {

struct LineRequest {
  std::string text;       // what to say, or the recording's transcript ("" none)
  std::string recording;  // a sound file to play instead of synthesis
  std::string voice;      // "" the session's
  int rate = 0;           // 0 the session's
  std::optional<Emotion> emotion;
  std::string tag;             // "" reports nothing
  bool stream = false;         // more comes with append(), until it says the end
  bool visemes = false;        // report each change of mouth shape
  std::shared_ptr<void> keep;  // held while its recording is needed (a temporary file's remover)
};

struct LineEvent {
  enum class Kind { Started, Word, Viseme, Finished, Interrupted, Failed } kind;
  std::string tag;
  size_t index = 0;    // Word: its index in the line; Viseme: the viseme (0..14)
  double seconds = 0;  // Word, Viseme: where it starts in the line
  std::string reason;  // Failed
  std::chrono::steady_clock::time_point at = std::chrono::steady_clock::now();  // Started: its sound handed to the sink
};

// What the sound did: for the bench and the viewer's summary.
struct SpeechStats {
  size_t linesStarted = 0;
  size_t piecesJoined = 0;       // pieces that joined a line already playing
  double silenceInserted = 0.0;  // seconds the sound ran dry inside lines, waiting for a piece
  double longestSilence = 0.0;   // the longest such wait
};

class SpeechSession {
public:
  using SinkFactory = std::function<std::unique_ptr<AudioSink>(int sampleRate)>;
  SpeechSession(SpeechOptions voice, SpeechAnimationOptions animation, SinkFactory sinks);
  SpeechSession(SpeechSession&&) noexcept;
  ~SpeechSession();

  void say(LineRequest line);  // after what is said and queued now
  // More of the streamed line `tag`: text to say, or a recording's piece
  // (`recording`, its transcript `text`); `end`: nothing more comes. False
  // if no streamed line with that tag is open.
  bool append(const std::string& tag, std::string text, std::string recording, bool end,
              std::shared_ptr<void> keep = {});
  bool streaming(const std::string& tag) const;
  // Cuts the sound and the mouth now (the mouth then closes over 150 ms);
  // what was queued or being made is dropped.
  void interrupt();
  // For the lines made from now on, and the idle head (which turns to it over `fadeSeconds`).
  void setEmotion(Emotion emotion, double fadeSeconds = 0.0);
  bool pending() const { return job_.valid() || made_ || !queue_.empty(); }
  // What waits to be said: lines, bytes of text, and that text's length at the speaking rate (estimated).
  size_t waitingLines() const { return queue_.size(); }
  size_t waitingText() const;
  double waitingSeconds() const;
  // Once a frame (after it is presented, where there is a window): reports
  // what the sound reached, joins a piece that is ready to the line playing,
  // starts the next line once nothing speaks (making the sink on the first:
  // `note` hears once if it cannot sound), and returns true if it did. A
  // failed synthesis (an unknown voice) throws its Error here for an untagged
  // line, and is a Failed event for a tagged one.
  bool update(const std::function<void(const std::string&)>& note);
  bool speaking() const;
  // The FAP values to show now: the line at the sink's clock while it speaks,
  // else the idle head at `idleSeconds` (a cut line blended into it).
  const FapValues& values(double idleSeconds);
  // The line's frame shown by the last values() and its length (0 while idle).
  size_t lineFrame() const { return lineFrame_; }
  size_t lineFrames() const;
  size_t lineSamples() const;
  const FapStream* lineStream()
      const;  // the line playing's FAP stream (nullptr while idle)  // the sound of the line playing (all its pieces so far), at the sink's rate
  size_t linesSpoken() const { return stats_.linesStarted; }
  const SpeechStats& stats() const { return stats_; }
  const AudioSink* sink() const { return sink_.get(); }
  AudioSink* sink() { return sink_.get(); }
  std::vector<LineEvent> takeEvents();

private:
  using Clock = std::chrono::steady_clock;
  struct Recording {
    std::string path, transcript;
    std::shared_ptr<void> keep;
  };
  struct Waiting {                     // a line queued, or a streamed line still arriving
    uint64_t serial = 0;               // which line (tags may be "")
    LineRequest request;               // its options and tag
    std::string text;                  // text not yet made into pieces
    std::deque<Recording> recordings;  // recordings not yet made into pieces
    bool open = false;                 // streamed, and its end not yet said
    bool begun = false;                // a piece of it made
    double pauseNext = 0.0;            // the pause the last piece's end asks of the next (seconds)
    Clock::time_point lastChunk;
  };
  struct Piece {  // what a job makes
    uint64_t serial = 0;
    Speech speech;
    std::string tag;
    bool first = true;  // the line's first piece (else it joins the line playing)
    bool visemes = false;
    bool betweenWords = false;  // cut after a whole word, mid-phrase: the next piece follows with no pause
    double pauseBefore = 0.0;   // seconds of silence it follows the piece before with (a sentence's, a comma's)
    SpeechAnimationOptions animation;
  };
  struct Current;  // the line playing
  void startJob();
  bool join(Piece& piece);
  void start(Piece piece);
  void reportProgress();
  void report(LineEvent::Kind kind, const std::string& tag, std::string reason = {});
  bool moreComing(uint64_t serial) const;  // a piece of that line is being made or waits
  double ahead(uint64_t serial) const;     // seconds of that line made and not yet heard

  SpeechOptions voice_;
  SpeechAnimationOptions animation_;
  SinkFactory sinks_;
  FapStream idle_;
  std::unique_ptr<FapStream> fadingFrom_;  // the idle head before the last emotion, while it fades
  double fadeSeconds_ = 0.0;
  std::unique_ptr<Current> current_;
  std::future<Piece> job_;
  uint64_t jobSerial_ = 0;
  std::optional<Piece> made_;  // a line's first piece, waiting for the line before it to end
  uint64_t serials_ = 0;
  std::vector<std::future<Piece>> abandoned_;  // interrupted synthesis, left to finish
  std::deque<Waiting> queue_;
  std::unique_ptr<AudioSink> sink_;
  std::vector<LineEvent> events_;
  SpeechStats stats_;
  // values(): what plays (idle or a line, and which revision of it), its sequencer, the release blend.
  struct Shown;
  std::unique_ptr<Shown> shown_;
  size_t lineFrame_ = 0;
};

}  // namespace facestyler::live
