// The live head (engine/live): streamed text cut into phrases, the speech
// session on a clock the test moves (ManualSink), pieces joined without a
// gap, a cut line's mouth closing, the gaze and streamed FAP frames.
#include "core/error.h"
#include "fap/fap_file.h"
#include "fap/high_level.h"
#include "live/audio_sink.h"
#include "live/fap_feed.h"
#include "live/gaze.h"
#include "live/internal/phrases.h"
#include "live/speech_session.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

using namespace facestyler;
using namespace facestyler::live;

TEST(Phrases, CutsAtSentencesPhrasesAndWords) {
  EXPECT_EQ(cutPoint("Hello there", false, CutAt::Phrase), 0u);
  EXPECT_EQ(cutPoint("Hello there, how", false, CutAt::Phrase), 13u);  // "Hello there, "
  EXPECT_EQ(cutPoint("Hello there, how", false, CutAt::Sentence), 0u);
  EXPECT_EQ(cutPoint("Well. Then", false, CutAt::Sentence), 6u);
  EXPECT_EQ(cutPoint("Hello.", false, CutAt::Sentence), 6u);       // a mark ending the text
  EXPECT_EQ(cutPoint("It costs 3.", false, CutAt::Sentence), 0u);  // may become 3.5
  EXPECT_EQ(cutPoint("It costs 3.5 now. Yes", false, CutAt::Sentence), 18u);
  EXPECT_EQ(cutPoint("one two thr", false, CutAt::Word), 8u);  // whole words only
  EXPECT_EQ(cutPoint("one", false, CutAt::Word), 0u);
  EXPECT_EQ(cutPoint("anything at all", true, CutAt::Sentence), 15u);
  EXPECT_EQ(cutPoint("   ", false, CutAt::Phrase), 0u);
  std::string many;
  for (int i = 0; i < 30; ++i) many += "word ";
  EXPECT_GT(cutPoint(many, false, CutAt::Sentence), 0u);  // a long run without a mark is cut at a word
  EXPECT_TRUE(blank(" \n\t"));
  EXPECT_FALSE(blank(" a "));
}

TEST(ManualSink, AppendKeepsTheClockAndCountsTheSilence) {
  ManualSink sink(1000);
  sink.play(std::vector<int16_t>(100, 1000));
  sink.advance(0.05);
  EXPECT_NEAR(sink.position(), 0.05, 1e-9);
  EXPECT_EQ(sink.append(std::vector<int16_t>(100, 2000)), 0u);  // before it ran out: no gap
  EXPECT_NEAR(sink.clipSeconds(), 0.2, 1e-9);
  sink.advance(0.2);  // ran out 50 ms ago
  EXPECT_TRUE(sink.finished());
  EXPECT_EQ(sink.append(std::vector<int16_t>(10, 3000)), 50u);  // the 50 ms heard become part of the clip
  EXPECT_NEAR(sink.position(), 0.25, 1e-9);
  const std::vector<int16_t> heard = sink.advance(0.01);
  EXPECT_EQ(heard.front(), 3000);
  sink.play(std::vector<int16_t>(1000, 8000));
  sink.advance(0.1);
  sink.stop();  // fades over 5 ms and ends there
  EXPECT_NEAR(sink.clipSeconds(), 0.105, 1e-9);
  EXPECT_LT(std::abs(sink.advance(0.005).back()), 8000 / 4);
}

namespace {

struct LiveRun {
  ManualSink* sink = nullptr;
  SpeechSession session{SpeechOptions{}, SpeechAnimationOptions{}, [this](int rate) {
                          auto s = std::make_unique<ManualSink>(rate);
                          sink = s.get();
                          return s;
                        }};
  double now = 0.0;
  std::vector<LineEvent> events;

  // One frame of `dt` seconds: the sound moves on, the session updates.
  void frame(double dt = 0.01) {
    if (sink) sink->advance(dt);
    now += dt;
    session.update({});
    session.values(now);
    for (LineEvent& e : session.takeEvents()) events.push_back(std::move(e));
  }
  // Frames until `done`, each at least its own length of real time (as a
  // viewer's are): the synthesis thread is never given less time than the
  // clock moves, however slow the build (a sanitizer's).
  template <typename F>
  bool until(F done, double seconds = 60.0) {
    const auto give = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!done()) {
      if (std::chrono::steady_clock::now() > give) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      frame(0.01);
    }
    return true;
  }
  size_t count(LineEvent::Kind kind) const {
    return size_t(std::count_if(events.begin(), events.end(), [&](const LineEvent& e) { return e.kind == kind; }));
  }
};

bool hasKind(const std::vector<LineEvent>& events, LineEvent::Kind kind) {
  return std::any_of(events.begin(), events.end(), [&](const LineEvent& e) { return e.kind == kind; });
}

}  // namespace

TEST(SpeechSession, ALineStartsSpeaksItsWordsAndFinishes) {
  LiveRun run;
  LineRequest line;
  line.text = "Hello there. How are you today?";
  line.tag = "a";
  line.visemes = true;
  run.session.say(line);
  ASSERT_TRUE(run.until([&] { return hasKind(run.events, LineEvent::Kind::Finished); }));
  ASSERT_FALSE(run.events.empty());
  EXPECT_EQ(run.events.front().kind, LineEvent::Kind::Started);
  EXPECT_EQ(run.events.back().kind, LineEvent::Kind::Finished);
  std::vector<size_t> words;
  for (const LineEvent& e : run.events)
    if (e.kind == LineEvent::Kind::Word) words.push_back(e.index);
  ASSERT_EQ(words.size(), 6u);  // two sentences, made one after the other, are one line
  for (size_t i = 0; i < words.size(); ++i) EXPECT_EQ(words[i], i);
  EXPECT_GT(run.count(LineEvent::Kind::Viseme), 6u);
  EXPECT_EQ(run.session.stats().linesStarted, 1u);
  EXPECT_EQ(run.session.stats().piecesJoined, 1u);  // the second sentence
  EXPECT_LE(run.session.stats().silenceInserted, 0.0);
}

TEST(SpeechSession, AStreamArrivingInPiecesPlaysWithoutAGap) {
  LiveRun run;
  LineRequest line;
  line.text = "Well, I think";
  line.tag = "s";
  line.stream = true;
  run.session.say(line);
  ASSERT_TRUE(run.until([&] { return hasKind(run.events, LineEvent::Kind::Started); }));  // "Well," at once
  // The rest arrives 200 ms apart, as a chatbot's tokens do.
  const char* pieces[] = {" that the answer", " is forty-two.", " It always", " was, and it", " will be."};
  for (const char* p : pieces) {
    const double until = run.now + 0.2;
    ASSERT_TRUE(run.until([&] { return run.now >= until; }));
    ASSERT_TRUE(run.session.append("s", p, {}, false));
  }
  ASSERT_TRUE(run.session.append("s", "", {}, true));
  EXPECT_FALSE(run.session.streaming("s"));
  ASSERT_TRUE(run.until([&] { return hasKind(run.events, LineEvent::Kind::Finished); }));
  EXPECT_EQ(run.count(LineEvent::Kind::Started), 1u);
  EXPECT_EQ(run.count(LineEvent::Kind::Finished), 1u);
  EXPECT_GE(run.session.stats().piecesJoined, 2u);
  // The synthesis here runs on a real thread while the test's clock moves 10 ms a
  // frame; what the sound waited for was at most a frame or two.
  EXPECT_LE(run.session.stats().longestSilence, 0.05);
  std::vector<size_t> words;
  for (const LineEvent& e : run.events)
    if (e.kind == LineEvent::Kind::Word) words.push_back(e.index);
  // 15 words, less where espeak-ng runs a word into the next ("that the" ending a piece is one).
  ASSERT_GE(words.size(), 13u);
  ASSERT_LE(words.size(), 15u);
  for (size_t i = 0; i < words.size(); ++i) EXPECT_EQ(words[i], i);
}

TEST(SpeechSession, AStreamWithNoMorePiecesEndsAndAnEmptyLineFinishes) {
  LiveRun run;
  LineRequest empty;
  empty.tag = "e";
  empty.stream = true;
  run.session.say(empty);
  EXPECT_TRUE(run.session.streaming("e"));
  EXPECT_FALSE(run.session.append("nobody", "x", {}, true));
  ASSERT_TRUE(run.session.append("e", "  ", {}, true));
  ASSERT_TRUE(run.until([&] { return hasKind(run.events, LineEvent::Kind::Finished); }));
  EXPECT_EQ(run.session.linesSpoken(), 0u);
}

TEST(SpeechSession, InterruptCutsTheSoundAndTheMouthClosesWithin150ms) {
  LiveRun run;
  LineRequest line;
  line.text = "Aaaah, this is a rather long line that will be cut short in the middle.";
  line.tag = "long";
  run.session.say(line);
  LineRequest next;
  next.text = "Never said.";
  next.tag = "next";
  run.session.say(next);
  ASSERT_TRUE(run.until([&] { return run.sink && run.sink->position() > 0.6; }));
  const FapValues speaking = run.session.values(run.now);
  const FapValues idle = [] {
    SpeechSession s(SpeechOptions{}, SpeechAnimationOptions{}, {});
    return s.values(0.0);
  }();
  run.session.interrupt();
  EXPECT_TRUE(run.sink->finished() || run.sink->clipSeconds() - run.sink->position() <= 0.006);  // cut at once
  EXPECT_EQ(run.count(LineEvent::Kind::Interrupted), 0u);
  for (LineEvent& e : run.session.takeEvents()) run.events.push_back(std::move(e));
  EXPECT_EQ(run.count(LineEvent::Kind::Interrupted), 2u);  // the line and the one queued
  // The next frame still shows most of the open mouth, blending towards the idle head...
  const double cut = run.now;
  run.frame(0.02);
  const FapValues& after = run.session.values(run.now);
  float open = 0.0f, left = 0.0f;
  for (size_t f : {2, 3, 4}) open += std::abs(speaking[f] - idle[f]), left += std::abs(after[f] - idle[f]);
  EXPECT_GT(left, 0.0f);
  EXPECT_LE(left, open);
  // ... and 150 ms later the mouth is the idle head's.
  while (run.now < cut + 0.16) run.frame(0.01);
  const FapValues& closed = run.session.values(run.now);
  for (size_t f : {2, 3, 4, 11, 12}) EXPECT_NEAR(closed[f], run.session.values(run.now)[f], 1e-3);
  EXPECT_FALSE(run.session.speaking());
  EXPECT_FALSE(run.session.pending());
}

TEST(Gaze, TurnsEyesFirstThenTheHeadAndLetsGo) {
  Gaze gaze;
  FapValues v{};
  gaze.look(Gaze::Mode::Fixed, 40.0, 10.0);
  const double au = 1e-5 * 180.0 / 3.14159265358979;  // degrees per angle unit
  FapValues early{};
  gaze.apply(early, 0.0, 0, 0);
  early = {};
  gaze.apply(early, 0.1, 0, 0);
  EXPECT_GT(std::abs(early[22]) * au, std::abs(early[48]) * au);  // the eyes lead
  for (double t = 0.1; t < 3.0; t += 0.02) {
    v = {};
    gaze.apply(v, t, 0, 0);
  }
  EXPECT_NEAR((v[22] + v[48]) * au, 40.0, 0.5);   // eyes + head = the target
  EXPECT_NEAR(v[22], v[23], 1e-3);                // both eyes
  EXPECT_LE(std::abs(v[22]) * au, 25.01);         // within the eyes' reach
  EXPECT_NEAR(-(v[24] + v[47]) * au, 10.0, 0.5);  // up is a negative FAP pitch
  gaze.look(Gaze::Mode::Camera);
  for (double t = 3.0; t < 6.0; t += 0.02) {
    v = {};
    gaze.apply(v, t, -30.0, 0.0);
  }
  EXPECT_NEAR((v[22] + v[48]) * au, -30.0, 0.5);
  gaze.look(Gaze::Mode::Idle);
  for (double t = 6.0; t < 9.0; t += 0.02) {
    v = {};
    v[22] = 123.0f;  // the idle head's own eyes come back
    gaze.apply(v, t, 0, 0);
  }
  EXPECT_NEAR(v[22], 123.0f, 1.0f);
  EXPECT_NEAR(v[48], 0.0f, 1.0f);
}

namespace {

// Frames alone: FAP 3 (open_jaw) set to `value`, `n` times.
std::string jawFrames(int value, int n) {
  std::string mask(68 * 2, ' ');
  for (size_t i = 0; i < 68; ++i) mask[2 * i] = i == 2 ? '1' : '0';
  std::string out;
  for (int i = 0; i < n; ++i) out += mask + "\n" + std::to_string(i) + " " + std::to_string(value) + "\n";
  return out;
}

}  // namespace

TEST(FapFeed, PlaysSentFramesOverTheHeadAndHandsBack) {
  FapFeed feed;
  feed.push(jawFrames(400, 5), "fap 1", "one", 0.0);  // 25 fps: 0.2 s
  feed.push("# a whole file\n2.1 test 50 2\n" + jawFrames(800, 2), "fap 2", "two", 0.0);
  EXPECT_EQ(feed.queued(), 7u);
  std::vector<std::string> finished;
  float peak = 0.0f;
  for (double t = 0.0; t < 1.5; t += 0.01) {
    FapValues v{};
    v[2] = 10.0f;   // the head's own jaw
    v[20] = 55.0f;  // a FAP the feed does not set: left alone
    feed.apply(v, t);
    EXPECT_FLOAT_EQ(v[20], 55.0f);
    peak = std::max(peak, v[2]);
    if (t > 0.02 && t < 0.15) EXPECT_GT(v[2], 100.0f);
    for (std::string& s : feed.takeFinished()) finished.push_back(s);
    if (t > 1.2) EXPECT_FLOAT_EQ(v[2], 10.0f);  // handed back
  }
  EXPECT_FLOAT_EQ(peak, 800.0f);
  EXPECT_EQ(finished, (std::vector<std::string>{"one", "two"}));
  EXPECT_FALSE(feed.playing());
  EXPECT_THROW(feed.push("1 0 1\n", "fap 3", "x", 0.0), Error);                     // one line, not a pair
  EXPECT_THROW(feed.push(jawFrames(1, 1) + "0 0\n1\n", "fap 4", "x", 0.0), Error);  // a bad mask
  try {
    feed.push("0 1\n", "fap 5", "x", 0.0);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fap 5"), std::string::npos) << e.what();
  }
}

TEST(SpeechSession, ANewEmotionFadesInOnTheIdleHead) {
  SpeechSession s(SpeechOptions{}, SpeechAnimationOptions{}, {});
  const FapValues& joy = expressionFaps(1);
  size_t k = 2;
  for (size_t i = 2; i < joy.size(); ++i)
    if (std::abs(joy[i]) > std::abs(joy[k])) k = i;
  const float before = s.values(1.0)[k];
  s.setEmotion(Emotion{1, 1.0}, 0.4);
  const float start = s.values(1.0)[k];
  const float mid = s.values(1.2)[k];
  const float after = s.values(1.5)[k];
  EXPECT_NEAR(start, before, 1e-3f);  // no jump
  EXPECT_GT(std::abs(after - before), 0.5f * std::abs(joy[k]));
  EXPECT_GT(std::abs(mid - before), 0.2f * std::abs(after - before));  // on its way
  EXPECT_LT(std::abs(mid - before), 0.8f * std::abs(after - before));
  s.setEmotion(Emotion{}, 0.0);  // no fade: at once
  EXPECT_NEAR(s.values(1.6)[k], before, 0.05f * std::abs(joy[k]));
}
