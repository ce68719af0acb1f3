#include "live/speech_session.h"

#include "core/error.h"
#include "fap/fap_sequencer.h"
#include "live/internal/phrases.h"
#include "media/audio_decode.h"
#include "speech/recorded_speech.h"

#include <cstdio>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

namespace facestyler::live {

namespace {

constexpr double kIdleSeconds = 60.0;     // the idle head's stream, looped
constexpr double kReleaseSeconds = 0.15;  // a line's mouth closing into the idle head (cut or ended)
constexpr double kOnsetSeconds = 0.06;    // the idle head's pose blending into a line's
constexpr double kLowAudio = 0.35;        // sound left when any whole words of a stream are made
constexpr double kStreamIdle = 5.0;       // a stream with no piece for this long is taken as ended
constexpr double kLeadKept = 0.01;        // silence kept before a piece that joins sound playing
constexpr double kTrailKept = 0.03;       // and after one cut between words
constexpr int kQuiet = 300;               // |sample| at or below it is silence
// The pauses espeak-ng makes inside one line at 175 words a minute, after a
// sentence and after a comma: a line made in pieces keeps them between pieces.
constexpr double kSentencePause = 0.31, kPhrasePause = 0.16;

// The pause the end of `text` (a piece cut from a line) asks before the next piece, at `rate`.
double pauseAfter(std::string_view text, int rate) {
  const size_t last = text.find_last_not_of(" \t\r\n");
  if (last == std::string_view::npos) return 0.0;
  const double scale = 175.0 / std::max(rate, 80);
  const std::string_view end = text.substr(0, last + 1);
  for (std::string_view m : {".", "!", "?", "\xE3\x80\x82", "\xEF\xBC\x81", "\xEF\xBC\x9F"})
    if (end.ends_with(m)) return kSentencePause * scale;
  for (std::string_view m : {",", ";", ":", "\xE2\x80\x94", "\xE2\x80\x93", "\xEF\xBC\x8C", "\xE3\x80\x81"})
    if (end.ends_with(m)) return kPhrasePause * scale;
  return text.find('\n') != std::string_view::npos ? kSentencePause * scale : 0.0;
}

template <typename T>
bool ready(const std::future<T>& f) {
  return f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

bool loud(int16_t s) { return std::abs(int(s)) > kQuiet; }

// Drops all but `keep` seconds of the silence before the first sound.
void trimLead(Speech& s, double keep) {
  const auto first = std::find_if(s.samples.begin(), s.samples.end(), loud);
  const auto kept = int64_t(keep * s.sampleRate);
  const int64_t cut = std::max<int64_t>(0, int64_t(first - s.samples.begin()) - kept);
  if (cut == 0) return;
  s.samples.erase(s.samples.begin(), s.samples.begin() + cut);
  for (TimedPhoneme& p : s.phonemes) p.sample = std::max<int64_t>(0, p.sample - cut);
  for (int64_t& w : s.wordStarts) w = std::max<int64_t>(0, w - cut);
}

// Drops all but `keep` seconds of the silence after the last sound.
void trimTrail(Speech& s, double keep) {
  const auto last = std::find_if(s.samples.rbegin(), s.samples.rend(), loud);
  const auto end = int64_t(s.samples.rend() - last) + int64_t(keep * s.sampleRate);
  if (end >= int64_t(s.samples.size())) return;
  s.samples.resize(size_t(end));
  std::erase_if(s.phonemes, [&](const TimedPhoneme& p) { return p.sample >= end; });
}

// The same speech at `rate` (a Flite voice is 16 kHz, the sink's rate that of the first line).
void toRate(Speech& s, int rate) {
  if (s.sampleRate == rate || s.sampleRate <= 0) return;
  const double k = double(rate) / s.sampleRate;
  MonoAudio a;
  a.samples = std::move(s.samples);
  a.sampleRate = s.sampleRate;
  s.samples = resampled(a, rate).samples;
  for (TimedPhoneme& p : s.phonemes) p.sample = std::llround(double(p.sample) * k);
  for (int64_t& w : s.wordStarts) w = std::llround(double(w) * k);
  s.sampleRate = rate;
}

}  // namespace

struct SpeechSession::Current {
  uint64_t serial = 0;
  std::string tag;
  Speech speech;  // every piece so far, with the silence the sink inserted between them
  std::vector<VisemeKey> visemes;
  FapStream stream;
  SpeechAnimationOptions animation;
  bool visemeEvents = false;
  bool betweenWords = false;  // its last piece was cut between words
  size_t revision = 0;        // each piece joined
  size_t nextWord = 0, nextViseme = 0;
  bool reported = false;  // its end reported

  void animate() {
    visemes = visemeTrack(speech);
    stream = speechFapStream(visemes, speech.seconds(), animation);
    ++revision;
  }
};

struct SpeechSession::Shown {
  const FapStream* stream = nullptr;
  size_t revision = 0;
  std::optional<FapSequencer> sequencer;
  size_t idleRevision = 0;  // the idle stream remade (a new emotion)
  bool line = false;        // a line was shown last
  FapValues last{};         // the values shown last
  FapValues from{};         // a blend's start
  double blendStart = -1.0, blendSeconds = 0.0;
  bool releaseNext = false;                   // a line cut: its mouth closes over kReleaseSeconds from the next frame
  std::optional<FapSequencer> fadeSequencer;  // the idle head before a new emotion
  double fadeStart = -1.0;
  FapValues faded{};
  FapValues out{};
};

SpeechSession::SpeechSession(SpeechOptions voice, SpeechAnimationOptions animation, SinkFactory sinks)
    : voice_(std::move(voice)),
      animation_(animation),
      sinks_(std::move(sinks)),
      idle_(speechFapStream({}, kIdleSeconds, animation)),
      shown_(std::make_unique<Shown>()) {}

SpeechSession::SpeechSession(SpeechSession&&) noexcept = default;
SpeechSession::~SpeechSession() = default;  // waits for any synthesis still running

void SpeechSession::say(LineRequest line) {
  Waiting w;
  w.serial = ++serials_;
  w.open = line.stream;
  w.text = line.recording.empty() ? line.text : std::string();
  if (!line.recording.empty()) w.recordings.push_back({line.recording, line.text, line.keep});
  line.keep.reset();
  w.request = std::move(line);
  w.lastChunk = Clock::now();
  queue_.push_back(std::move(w));
  if (!job_.valid() && !made_) startJob();
}

bool SpeechSession::append(const std::string& tag, std::string text, std::string recording, bool end,
                           std::shared_ptr<void> keep) {
  for (Waiting& w : queue_)
    if (w.open && !tag.empty() && w.request.tag == tag) {
      if (!recording.empty()) w.recordings.push_back({std::move(recording), std::move(text), std::move(keep)});
      else
        w.text += text;
      w.open = !end;
      w.lastChunk = Clock::now();
      if (!job_.valid() && !made_) startJob();
      return true;
    }
  return false;
}

bool SpeechSession::streaming(const std::string& tag) const {
  return std::any_of(queue_.begin(), queue_.end(),
                     [&](const Waiting& w) { return w.open && !tag.empty() && w.request.tag == tag; });
}

double SpeechSession::ahead(uint64_t serial) const {
  if (current_ && current_->serial == serial && sink_) return std::max(0.0, sink_->clipSeconds() - sink_->position());
  if (made_ && made_->serial == serial) return made_->speech.seconds();
  return 0.0;
}

void SpeechSession::startJob() {
  while (!queue_.empty()) {
    Waiting& w = queue_.front();
    Piece piece;
    piece.serial = w.serial;
    piece.tag = w.request.tag;
    piece.first = !w.begun;
    piece.visemes = w.request.visemes;
    piece.animation = animation_;
    if (w.request.emotion) piece.animation.emotion = *w.request.emotion;
    SpeechOptions voice = voice_;
    if (!w.request.voice.empty()) voice.voice = w.request.voice;
    if (w.request.rate) voice.rate = w.request.rate;
    if (!w.recordings.empty()) {
      Recording r = std::move(w.recordings.front());
      w.recordings.pop_front();
      w.begun = true;
      jobSerial_ = w.serial;
      job_ = std::async(std::launch::async, [r = std::move(r), voice, piece = std::move(piece)]() mutable {
        RecordingOptions options;
        options.voice = voice;
        options.note = [](const std::string& n) { std::fprintf(stderr, "facestyler: note: %s\n", n.c_str()); };
        piece.speech = speechFromRecording(r.path, r.transcript, options);
        return std::move(piece);
      });
      return;
    }
    // Text: a sentence at a time; a stream's first phrase at once, then whole
    // sentences while there is sound ahead, any whole words when it runs low.
    size_t n = 0;
    bool betweenWords = false;
    if (!w.open) {
      n = cutPoint(w.text, false, CutAt::Sentence);
      if (!n) n = w.text.size();
    } else if (!w.begun) {
      n = cutPoint(w.text, false, CutAt::Phrase);
    } else {
      const bool low = ahead(w.serial) < kLowAudio;
      n = cutPoint(w.text, false, low ? CutAt::Phrase : CutAt::Sentence);
      if (!n && low) n = cutPoint(w.text, false, CutAt::Word), betweenWords = n > 0;
    }
    std::string text = w.text.substr(0, n);
    w.text.erase(0, n);
    if (n && !blank(text)) {
      piece.pauseBefore = w.begun ? w.pauseNext : 0.0;
      w.pauseNext = betweenWords ? 0.0 : pauseAfter(text, voice.rate);
      w.begun = true;
      jobSerial_ = w.serial;
      piece.betweenWords = betweenWords;
      job_ = std::async(std::launch::async,
                        [text = std::move(text), voice, betweenWords, piece = std::move(piece)]() mutable {
                          piece.speech = synthesize(text, voice);
                          if (betweenWords) trimTrail(piece.speech, kTrailKept);
                          return std::move(piece);
                        });
      return;
    }
    if (w.open || !blank(w.text)) return;  // a stream waiting for its next words
    // Said whole. A line that held nothing to say is finished at once.
    if (!w.begun) report(LineEvent::Kind::Finished, w.request.tag);
    queue_.pop_front();
  }
}

size_t SpeechSession::waitingText() const {
  size_t n = 0;
  for (const Waiting& w : queue_) n += w.text.size();
  return n;
}

double SpeechSession::waitingSeconds() const {
  double seconds = 0.0;
  for (const Waiting& w : queue_) {
    size_t words = 0;
    for (size_t i = 0; i < w.text.size(); ++i)
      if (w.text[i] != ' ' && (i + 1 == w.text.size() || w.text[i + 1] == ' ')) ++words;
    seconds += double(words) * 60.0 / (w.request.rate ? w.request.rate : voice_.rate);
  }
  return seconds;
}

bool SpeechSession::moreComing(uint64_t serial) const {
  if (job_.valid() && jobSerial_ == serial) return true;
  if (made_ && made_->serial == serial) return true;
  return !queue_.empty() && queue_.front().serial == serial;
}

void SpeechSession::report(LineEvent::Kind kind, const std::string& tag, std::string reason) {
  if (tag.empty()) return;
  LineEvent e{kind, tag};
  e.reason = std::move(reason);
  events_.push_back(std::move(e));
}

void SpeechSession::interrupt() {
  std::set<uint64_t> cut;
  const auto cutLine = [&](uint64_t serial, const std::string& tag) {
    if (cut.insert(serial).second) report(LineEvent::Kind::Interrupted, tag);
  };
  if (current_ && !current_->reported) {
    cutLine(current_->serial, current_->tag);
    shown_->releaseNext = speaking();
  }
  current_.reset();
  if (sink_) sink_->stop();
  if (job_.valid()) {
    abandoned_.push_back(std::move(job_));
    for (const Waiting& w : queue_)
      if (w.serial == jobSerial_) cutLine(w.serial, w.request.tag);
  }
  if (made_) cutLine(made_->serial, made_->tag);
  made_.reset();
  for (const Waiting& w : queue_) cutLine(w.serial, w.request.tag);
  queue_.clear();
}

void SpeechSession::setEmotion(Emotion emotion, double fadeSeconds) {
  animation_.emotion = emotion;
  fadingFrom_.reset();
  shown_->fadeSequencer.reset();
  if (fadeSeconds > 0.0) {
    fadingFrom_ = std::make_unique<FapStream>(std::move(idle_));
    fadeSeconds_ = fadeSeconds;
    shown_->fadeStart = -1.0;  // from the next frame
  }
  idle_ = speechFapStream({}, kIdleSeconds, animation_);
  ++shown_->idleRevision;
}

void SpeechSession::reportProgress() {
  if (!current_ || !sink_) return;
  Current& c = *current_;
  const double at = sink_->position();
  const double rate = c.speech.sampleRate;
  for (; c.nextWord < c.speech.wordStarts.size() && double(c.speech.wordStarts[c.nextWord]) / rate <= at; ++c.nextWord)
    if (!c.tag.empty()) {
      LineEvent e{LineEvent::Kind::Word, c.tag};
      e.index = c.nextWord;
      e.seconds = double(c.speech.wordStarts[c.nextWord]) / rate;
      events_.push_back(std::move(e));
    }
  for (; c.nextViseme < c.visemes.size() && c.visemes[c.nextViseme].seconds <= at; ++c.nextViseme)
    if (c.visemeEvents && !c.tag.empty()) {
      LineEvent e{LineEvent::Kind::Viseme, c.tag};
      e.index = size_t(c.visemes[c.nextViseme].viseme);
      e.seconds = c.visemes[c.nextViseme].seconds;
      events_.push_back(std::move(e));
    }
  if (sink_->finished() && !c.reported && !moreComing(c.serial)) {
    report(LineEvent::Kind::Finished, c.tag);
    c.reported = true;
  }
}

bool SpeechSession::join(Piece& piece) {
  if (!current_ || current_->serial != piece.serial || !sink_) return false;
  Current& c = *current_;
  Speech& s = piece.speech;
  toRate(s, sink_->sampleRate());
  // After a cut between words the sound goes straight on; after a sentence or
  // a phrase, the synthesiser's own pause stays.
  if (c.betweenWords) trimLead(s, kLeadKept);
  c.betweenWords = piece.betweenWords;
  // The pause a sentence or a phrase ends with: what silence there is (the
  // line's end, the piece's start), made up to it.
  if (piece.pauseBefore > 0.0) {
    const auto last = std::find_if(c.speech.samples.rbegin(), c.speech.samples.rend(), loud);
    const auto first = std::find_if(s.samples.begin(), s.samples.end(), loud);
    const auto have = size_t(last - c.speech.samples.rbegin()) + size_t(first - s.samples.begin());
    const auto want = size_t(piece.pauseBefore * s.sampleRate);
    if (have < want) {
      const auto pad = int64_t(want - have);
      s.samples.insert(s.samples.begin(), size_t(pad), int16_t(0));
      for (TimedPhoneme& p : s.phonemes) p.sample += pad;
      for (int64_t& w : s.wordStarts) w += pad;
      s.phonemes.insert(s.phonemes.begin(), TimedPhoneme{"", 0});
    }
  }
  const size_t gap = sink_->append(s.samples);
  const double gapSeconds = double(gap) / sink_->sampleRate();
  stats_.silenceInserted += gapSeconds;
  stats_.longestSilence = std::max(stats_.longestSilence, gapSeconds);
  ++stats_.piecesJoined;
  Speech& all = c.speech;
  if (gap) {
    all.phonemes.push_back({"", int64_t(all.samples.size())});
    all.samples.resize(all.samples.size() + gap, 0);
  }
  const auto base = int64_t(all.samples.size());
  all.samples.insert(all.samples.end(), s.samples.begin(), s.samples.end());
  for (const TimedPhoneme& p : s.phonemes) all.phonemes.push_back({p.ipa, p.sample + base});
  const int textBase = all.text.empty() ? 0 : int(all.text.size()) + 1;
  for (size_t i = 0; i < s.wordStarts.size(); ++i) {
    all.wordStarts.push_back(s.wordStarts[i] + base);
    const int offset = i < s.wordOffsets.size() ? s.wordOffsets[i] : -1;
    all.wordOffsets.push_back(offset < 0 ? -1 : offset + textBase);
  }
  all.text += (all.text.empty() ? "" : " ") + s.text;
  c.animate();
  return true;
}

void SpeechSession::start(Piece piece) {
  if (!sink_) sink_ = sinks_(piece.speech.sampleRate);
  toRate(piece.speech, sink_->sampleRate());
  auto c = std::make_unique<Current>();
  c->serial = piece.serial;
  c->tag = piece.tag;
  c->animation = piece.animation;
  c->visemeEvents = piece.visemes;
  c->betweenWords = piece.betweenWords;
  c->speech = std::move(piece.speech);
  c->animate();
  sink_->play(c->speech.samples);
  current_ = std::move(c);
  report(LineEvent::Kind::Started, current_->tag);
  ++stats_.linesStarted;
}

bool SpeechSession::update(const std::function<void(const std::string&)>& note) {
  std::erase_if(abandoned_, [](const std::future<Piece>& f) { return ready(f); });
  reportProgress();
  const auto now = Clock::now();
  for (Waiting& w : queue_)
    if (w.open && std::chrono::duration<double>(now - w.lastChunk).count() > kStreamIdle) w.open = false;
  if (!job_.valid() && !made_) startJob();
  if (job_.valid() && ready(job_)) {
    const uint64_t serial = jobSerial_;
    std::string tag;
    for (const Waiting& w : queue_)
      if (w.serial == serial) tag = w.request.tag;
    if (current_ && current_->serial == serial) tag = current_->tag;
    try {
      made_ = job_.get();  // rethrows a failed synthesis
    } catch (const Error& e) {
      // The whole line fails: what else of it waits is dropped, and a line playing stops there.
      std::erase_if(queue_, [&](const Waiting& w) { return w.serial == serial; });
      if (current_ && current_->serial == serial) current_->reported = true;
      startJob();
      if (tag.empty()) throw;
      report(LineEvent::Kind::Failed, tag, e.what());
      return false;
    }
  }
  bool started = false;
  if (made_ && !made_->first) {
    join(*made_);  // (a line cut meanwhile: the piece is dropped)
    made_.reset();
  } else if (made_ && !speaking() && !(current_ && moreComing(current_->serial) && current_->serial != made_->serial)) {
    const bool first = !sink_;
    start(std::move(*made_));
    made_.reset();
    if (first && note && !sink_->unavailable().empty()) note(sink_->unavailable() + "; speaking silently");
    started = true;
  }
  if (!job_.valid() && !made_) startJob();  // the next piece is made while this one speaks
  return started;
}

size_t SpeechSession::lineFrames() const { return speaking() ? current_->stream.frames.size() : 0; }

const FapStream* SpeechSession::lineStream() const { return speaking() ? &current_->stream : nullptr; }

size_t SpeechSession::lineSamples() const { return current_ ? current_->speech.samples.size() : 0; }

bool SpeechSession::speaking() const { return current_ && sink_ && !sink_->finished(); }

const FapValues& SpeechSession::values(double idleSeconds) {
  Shown& sh = *shown_;
  const bool line = speaking();
  const FapStream& stream = line ? current_->stream : idle_;
  const size_t revision = line ? current_->revision : sh.idleRevision;
  if (&stream != sh.stream || revision != sh.revision || !sh.sequencer) {
    sh.sequencer.emplace(stream);
    sh.stream = &stream;
    sh.revision = revision;
  }
  size_t f = 0;
  if (line) {
    f = std::min(size_t(std::floor(sink_->position() * stream.fps)), stream.frames.size() - 1);
  } else {
    f = size_t(std::fmod(std::max(idleSeconds, 0.0), kIdleSeconds) * stream.fps) % stream.frames.size();
  }
  lineFrame_ = line ? f : 0;
  const FapValues* target = &sh.sequencer->values(f);
  // A new emotion on the idle head fades in from the old one.
  if (fadingFrom_) {
    if (sh.fadeStart < 0.0) sh.fadeStart = idleSeconds;
    const double u = (idleSeconds - sh.fadeStart) / fadeSeconds_;
    if (u >= 1.0) {
      fadingFrom_.reset();
      sh.fadeSequencer.reset();
    } else if (!line) {
      if (!sh.fadeSequencer) sh.fadeSequencer.emplace(*fadingFrom_);
      const FapValues& old = sh.fadeSequencer->values(f);
      const auto w = float(u);
      for (size_t i = 0; i < sh.faded.size(); ++i) sh.faded[i] = old[i] + ((*target)[i] - old[i]) * w;
      target = &sh.faded;
    }
  }
  // A switch between a line and the idle head blends from what was shown.
  if (line != sh.line || sh.releaseNext) {
    sh.from = sh.last;
    sh.blendStart = idleSeconds;
    sh.blendSeconds = line ? kOnsetSeconds : kReleaseSeconds;
    sh.releaseNext = false;
  }
  sh.line = line;
  const double t = sh.blendSeconds > 0 ? (idleSeconds - sh.blendStart) / sh.blendSeconds : 1.0;
  if (t >= 0.0 && t < 1.0) {
    const auto w = float(t * t * (3.0 - 2.0 * t));
    for (size_t i = 0; i < sh.out.size(); ++i) sh.out[i] = sh.from[i] + ((*target)[i] - sh.from[i]) * w;
  } else {
    sh.out = *target;
  }
  sh.last = sh.out;
  return sh.out;
}

std::vector<LineEvent> SpeechSession::takeEvents() {
  std::vector<LineEvent> out;
  out.swap(events_);
  return out;
}

}  // namespace facestyler::live
