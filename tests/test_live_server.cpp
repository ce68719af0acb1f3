// facestyler serve's engine (serve/live_server.h) on the GPU, validation on:
// a head told to speak mid-stream is written as fragmented MP4 (and as raw
// frames and PCM in NUT), decoded back with libavformat: frames at n / fps,
// the sound from 0, and the mouth shown in each frame closed on the decoded
// sound's pauses, within 40 ms.
#include "live/audio_sink.h"
#include "speech/speech_animation.h"
#include "live/live_head.h"
#include "media/internal/media_probe.h"
#include "serve/live_server.h"
#include "speech_timing.h"
#include "talking_head_fixture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <string>
#include <thread>

#include <unistd.h>

using namespace facestyler;
namespace fs = std::filesystem;

namespace {

class LiveServerTest : public test::TalkingHeadTest {
protected:
  struct Served {
    ProbedMedia media;
    std::vector<float> mouth;  // each frame's mouth opening (its lip and jaw FAPs)
    std::vector<int> visemes;  // each frame's dominant viseme (0 while idle)
    size_t frames = 0;
  };
  Served serve(const std::string& container, const fs::path& path) {
    TalkingHead scene(ctx(), test::proceduralAssets(head()), rig(), VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_D32_SFLOAT, 2);
    serve::LiveServerOptions options;
    options.output = path;
    options.container = container;
    options.width = 160;
    options.height = 120;
    options.realtime = false;
    const int rate = options.sampleRate;
    live::LiveHead live(live::SpeechSession({}, {}, [rate](int) { return std::make_unique<live::ManualSink>(rate); }));
    Served out;
    size_t quietSince = 0;
    options.script = [&](size_t f, live::LiveHead& h) {
      if (f == 10) {  // 0.4 s in, as a client's message would
        live::LineRequest line;
        line.text = "Hello there. This is the server, with pauses. Now we say goodbye.";
        h.speech().say(std::move(line));
      }
      // Wait for the synthesis thread: the stream's clock is its frames, not the wall.
      while (f >= 10 && h.speech().pending() && !h.speech().speaking()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        h.speech().update({});
      }
      if (f > 10 && !h.speech().pending() && !h.speech().speaking()) {
        if (!quietSince) quietSince = f;
        return f < quietSince + 12;
      }
      return f < 2000;
    };
    options.shown = [&](size_t, const FapValues& v) {
      const FapStream* line = live.speech().lineStream();
      out.visemes.push_back(line ? dominantViseme(line->frames[live.speech().lineFrame()]) : 0);
      float open = 0.0f;
      for (size_t i : {2u, 3u, 4u, 5u, 6u, 7u, 8u, 9u, 10u, 11u, 12u, 50u, 51u, 52u, 53u, 54u, 55u, 56u, 57u, 58u, 59u})
        open += std::abs(v[i]);
      out.mouth.push_back(open);
    };
    const serve::LiveServerStats stats = serveLive(ctx(), scene, live, nullptr, options);
    out.frames = stats.frames;
    out.media = probeMedia(path);
    return out;
  }
};

// Runs of frames whose mouth is nearly shut (under a fifth of its typical
// opening while speaking), at least 3 frames, not touching either end.
std::vector<test::Interval> closedRuns(const std::vector<float>& mouth, double fps) {
  std::vector<float> open;
  for (float m : mouth)
    if (m > 0.0f) open.push_back(m);
  std::sort(open.begin(), open.end());
  const float threshold = open.empty() ? 0.0f : 0.2f * open[open.size() * 3 / 4];
  std::vector<test::Interval> runs;
  size_t first = 0;
  bool inRun = false, seenOpen = false;
  for (size_t f = 0; f <= mouth.size(); ++f) {
    const bool closed = f < mouth.size() && mouth[f] < threshold;
    if (f < mouth.size() && !closed) seenOpen = true;
    if (closed && !inRun) first = f, inRun = true;
    if (!closed && inRun) {
      inRun = false;
      if (f < mouth.size() && seenOpen && f - first >= 3) runs.push_back({double(first) / fps, double(f) / fps});
    }
  }
  return runs;
}

}  // namespace

TEST_F(LiveServerTest, StreamsFragmentedMp4WithTheMouthOnTheSound) {
  const fs::path dir = fs::temp_directory_path() / ("facestyler_live_server_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const Served s = serve("fmp4", dir / "live.mp4");
  const ProbedMedia& m = s.media;
  EXPECT_EQ(m.videoCodec, "h264");
  EXPECT_EQ(m.audioCodec, "aac");
  ASSERT_EQ(m.videoFrameSeconds.size(), s.frames);
  ASSERT_GT(s.frames, 100u);
  for (size_t n = 0; n < s.frames; ++n) ASSERT_NEAR(m.videoFrameSeconds[n], double(n) / 25.0, 1e-3) << "frame " << n;
  // The sound from 0: fragmented MP4 has no edit list to hide AAC's priming
  // (one frame, 1,024 samples), so it sits before 0, where players drop it.
  EXPECT_LE(m.audioStartSeconds, 1e-3);
  EXPECT_GE(m.audioStartSeconds, -1024.0 / m.sampleRate - 1e-3);
  std::vector<float> audio(m.audio.begin() + std::lround(-m.audioStartSeconds * m.sampleRate), m.audio.end());
  EXPECT_NEAR(double(audio.size()) / m.sampleRate, double(s.frames) / 25.0, 0.05);
  // The line starts 0.4 s in: silence before it.
  double early = 0.0;
  for (size_t i = 0; i < size_t(0.35 * m.sampleRate); ++i) early = std::max(early, double(std::abs(audio[i])));
  EXPECT_LT(early, 0.01);
  // The mouth shut on the sound's pauses: each pause's start and end within 40 ms.
  const std::vector<test::Interval> pauses = test::silences(audio, m.sampleRate);
  // The mouth's rests: frames whose dominant viseme is none (as say's lip-sync test reads them).
  FapStream seen;
  seen.fps = 25.0;
  for (int v : s.visemes) {
    FapFrame f;
    f.mask[0] = true;
    f.viseme = {v, v, 63, true};
    seen.frames.push_back(f);
  }
  const std::vector<test::Interval> shut = test::neutralRuns(seen);
  // And the values drawn follow: the mouth opens while the line speaks, and rests where it rests.
  const std::vector<test::Interval> drawnShut = closedRuns(s.mouth, 25.0);
  EXPECT_GE(drawnShut.size(), 2u);
  ASSERT_GE(pauses.size(), 2u);  // the two sentence ends
  const std::vector<const test::Interval*> match = test::matchIntervals(pauses, shut);
  for (size_t i = 0; i < pauses.size(); ++i) {
    ASSERT_NE(match[i], nullptr) << "pause at " << pauses[i].start << " s: the mouth keeps moving";
    std::printf("pause %.3f-%.3f s, mouth shut %.3f-%.3f s\n", pauses[i].start, pauses[i].end, match[i]->start,
                match[i]->end);
    EXPECT_LE(std::abs(match[i]->start - pauses[i].start), 0.040) << "pause at " << pauses[i].start;
    EXPECT_LE(std::abs(match[i]->end - pauses[i].end), 0.040) << "pause at " << pauses[i].start;
  }
  fs::remove_all(dir);
}

TEST_F(LiveServerTest, StreamsRawFramesAndPcmInNut) {
  const fs::path dir = fs::temp_directory_path() / ("facestyler_live_server_nut_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const Served s = serve("nut", dir / "live.nut");
  EXPECT_EQ(s.media.videoCodec, "rawvideo");
  EXPECT_EQ(s.media.audioCodec, "pcm_s16le");
  EXPECT_EQ(s.media.width, 160);
  ASSERT_EQ(s.media.videoFrameSeconds.size(), s.frames);
  EXPECT_NEAR(double(s.media.audio.size()) / s.media.sampleRate, double(s.frames) / 25.0, 1e-3);
  fs::remove_all(dir);
}
