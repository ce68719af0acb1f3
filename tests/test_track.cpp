// Video in (media/video_reader.h) and tracking (track/): frames and their
// times read back from files this test writes and from the real webcam
// recordings in ../shared/data/video; the FAP fit recovering a pose and an
// expression it is shown; a short real track; and bad input.
#include "animation/animation_rig.h"
#include "core/error.h"
#include "expect_error.h"
#include "fap/fap_file.h"
#include "head/generic_head.h"
#include "landmarks/auto_place.h"
#include "media/video_reader.h"
#include "media/video_writer.h"
#include "track/fap_fit.h"
#include "track/internal/one_euro.h"
#include "track/video_track.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

namespace fs = std::filesystem;
using namespace facestyler;

namespace {

// A folder of this process's own, removed when it exits.
struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("facestyler_track_test_" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

fs::path scratch(const std::string& name) {
  static const Scratch s;
  return s.dir / name;
}

fs::path video(const std::string& name) { return fs::path(FACESTYLER_VIDEO_DIR) / name; }

void writeTestVideo(const fs::path& path, int frames, int w = 160, int h = 120) {
  VideoSettings s;
  s.width = w;
  s.height = h;
  s.fps = 25;
  VideoWriter writer(path, s, {});
  for (int f = 0; f < frames; ++f) {
    Image8 image(w, h);
    for (int i = 0; i < w * h; ++i) {
      image.pixels[size_t(i) * 4 + 0] = uint8_t(f * 8);
      image.pixels[size_t(i) * 4 + 1] = uint8_t(i % w);
      image.pixels[size_t(i) * 4 + 2] = 90;
      image.pixels[size_t(i) * 4 + 3] = 255;
    }
    writer.addFrame(std::move(image));
  }
  writer.finish();
}

const GenericHead& head() {
  static const GenericHead h = loadMakeHumanHead();
  return h;
}
const AnimationRig& rig() {
  static const AnimationRig r = buildAnimationRig(head());
  return r;
}

}  // namespace

TEST(VideoReader, ReadsEveryFrameWithItsTimeAtAWorkingSize) {
  const fs::path path = scratch("frames.mp4");
  writeTestVideo(path, 30);
  VideoReadOptions o;
  o.maxSide = 80;
  VideoReader reader(path.string(), o);
  EXPECT_EQ(reader.info().width, 160);
  EXPECT_EQ(reader.info().workWidth, 80);
  EXPECT_EQ(reader.info().workHeight, 60);
  EXPECT_NEAR(reader.info().fps, 25.0, 1e-6);
  EXPECT_FALSE(reader.info().hasAudio);
  VideoFrame f;
  int n = 0;
  double last = -1.0;
  while (reader.next(f)) {
    EXPECT_EQ(f.image.width, 80);
    EXPECT_NEAR(f.seconds, n / 25.0, 1e-3);
    EXPECT_GT(f.seconds, last);
    // The red ramp survives coding: frame n is about 8n.
    EXPECT_NEAR(int(f.image.at(40, 30)[0]), n * 8, 12) << "frame " << n;
    last = f.seconds;
    ++n;
  }
  EXPECT_EQ(n, 30);
}

TEST(VideoReader, ReadsTheRealWebcamRecordingAndAGeneratedSource) {
  VideoReader reader(video("talk_b.mp4").string());
  EXPECT_EQ(reader.info().width, 400);
  EXPECT_EQ(reader.info().height, 300);
  EXPECT_NEAR(reader.info().fps, 25.0, 0.01);
  EXPECT_NEAR(double(reader.info().frameCountEstimate), 765.0, 2.0);
  VideoReader generated("lavfi:testsrc2=size=128x96:rate=10:duration=1");
  VideoFrame f;
  int n = 0;
  while (generated.next(f)) ++n;
  EXPECT_EQ(n, 10);
  EXPECT_EQ(f.image.width, 128);
}

TEST(VideoReader, BadInputNamesTheFile) {
  std::string message;
  EXPECT_EQ(errorKindOf([] { VideoReader r(scratch("missing.mp4").string()); }, &message), ErrorKind::Io);
  EXPECT_NE(message.find("missing.mp4"), std::string::npos) << message;
  // An audio-only file.
  const fs::path wav = scratch("voice.wav");
  writeWav(wav, MonoAudio{std::vector<int16_t>(22050, 100), 22050});
  EXPECT_EQ(errorKindOf([&] { VideoReader r(wav.string()); }, &message), ErrorKind::InvalidInput);
  EXPECT_NE(message.find("no video stream"), std::string::npos) << message;
  // A format FFmpeg reads that is no video container: refused before its demuxer runs.
  const fs::path subtitles = scratch("lines.srt");
  std::ofstream(subtitles) << "1\n00:00:01,000 --> 00:00:02,000\nHello\n\n2\n00:00:03,000 --> 00:00:04,000\nThere\n";
  EXPECT_EQ(errorKindOf([&] { VideoReader r(subtitles.string()); }, &message), ErrorKind::InvalidInput);
  EXPECT_NE(message.find("lines.srt: holds no video stream it reads: it is a SubRip"), std::string::npos) << message;
  EXPECT_NE(message.find("Matroska/WebM"), std::string::npos) << message;
  // Not a video at all.
  const fs::path junk = scratch("junk.mp4");
  std::ofstream(junk) << std::string(5000, 'x');
  EXPECT_NE(errorKindOf([&] { VideoReader r(junk.string()); }, &message), ErrorKind::Vulkan);
  EXPECT_NE(message.find("junk.mp4"), std::string::npos) << message;
  // A truncated recording: what was read stays read, the rest is an error or the end.
  const fs::path whole = scratch("whole.mp4"), cut = scratch("cut.mkv");
  {
    VideoSettings s;
    s.width = 64;
    s.height = 48;
    s.container = "";
    VideoWriter w(cut, s, {});
    for (int i = 0; i < 20; ++i) w.addFrame(Image8(64, 48, 128));
    w.finish();
  }
  fs::resize_file(cut, fs::file_size(cut) / 2);
  int n = 0;
  try {
    VideoReader r(cut.string());
    VideoFrame f;
    while (r.next(f)) ++n;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cut.mkv"), std::string::npos) << e.what();
  }
  EXPECT_LT(n, 20);
  EXPECT_EQ(errorKindOf([] { VideoReader r("nosuchdevice:/dev/x"); }), ErrorKind::Io);
}

TEST(FapFit, AnEyesOpeningIsItsLidsGapOverItsWidthFacingTheCamera) {
  Landmarks68 lm{};
  const glm::vec2 eye[6] = {{0, 0}, {3, -2}, {7, -2}, {10, 0}, {7, 2}, {3, 2}};
  for (int k = 0; k < 6; ++k) lm[36 + size_t(k)] = eye[k] + glm::vec2(100, 100);
  EXPECT_NEAR(eyeOpening(lm, 36), 0.4f, 1e-5f);
  FittedFace turned;
  turned.faps[48] = 0.5f / Fapu::AU;  // a turn narrows the eye: its opening facing the camera is less
  EXPECT_NEAR(facingOpening(0.4f, turned), 0.4f * std::cos(0.5f), 1e-4f);
}

TEST(OneEuro, StillSignalsSettleAndFastOnesFollow) {
  OneEuroFilter f;
  double y = 0.0;
  for (int i = 0; i < 50; ++i) y = f(i % 2 ? 1.0 : -1.0, 0.04);  // +-1 jitter at 25 fps
  EXPECT_LT(std::abs(y), 0.5);
  OneEuroFilter g({1.5, 0.5, 1.0});
  for (int i = 0; i < 10; ++i) y = g(0.0, 0.04);
  for (int i = 0; i < 4; ++i) y = g(100.0, 0.04);  // a step: a fast signal is followed within a few frames
  EXPECT_GT(y, 90.0);
  EXPECT_NEAR(f.restDelay(), 1.0 / (2.0 * 3.14159265 * 1.5), 1e-3);
}

// The fit shown landmarks made from the rig's own motion (each landmark the
// least-squares solution of the FDP averages it stands in) finds the pose and
// the expression that made them. (The fit's model is the head's points made
// shallower, as dlib's landmarks move: the landmarks here are made from the
// same model, so it is the fit alone that is tested.)
TEST(FapFit, RecoversAPoseAndAnExpressionFromTheRigsOwnLandmarks) {
  const FapFitter fitter(head(), rig());
  const TrackCamera camera{700.0f, {320.0f, 240.0f}};
  FittedFace truth;
  truth.faps[2] = 500.0f;                 // open_jaw
  truth.faps[30] = truth.faps[31] = 200;  // inner brows raised
  truth.faps[47] = 0.12f / Fapu::AU;      // pitch
  truth.faps[48] = -0.3f / Fapu::AU;      // yaw
  truth.faps[49] = 0.05f / Fapu::AU;      // roll
  truth.translation = {0.01f, -0.02f, 0.6f};
  const std::vector<glm::vec2> pts = fitter.project(truth, camera);
  // Landmarks whose FDP averages are `pts`, least squares.
  const auto& table = landmarkToFdp();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(long(pts.size()) + 68, 68);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(long(pts.size()) + 68, 2);
  size_t row = 0;
  for (const LandmarkMapping& m : table) {
    if (head().fdpVertex[fdpIndex(m.fdp)] == kOffSurface) continue;
    for (int l : m.landmarks) A(long(row), l) = 1.0 / double(m.landmarks.size());
    b(long(row), 0) = pts[row].x;
    b(long(row), 1) = pts[row].y;
    ++row;
  }
  ASSERT_EQ(row, pts.size());
  for (int l = 0; l < 68; ++l) {  // landmarks no FDP uses stay near the face's middle
    A(long(row) + l, l) = 1e-3;
    b(long(row) + l, 0) = 1e-3 * 320.0;
    b(long(row) + l, 1) = 1e-3 * 240.0;
  }
  const Eigen::MatrixXd L = A.colPivHouseholderQr().solve(b);
  Landmarks68 lm{};
  for (int l = 0; l < 68; ++l) lm[size_t(l)] = {float(L(l, 0)), float(L(l, 1))};
  const FittedFace got = fitter.fit(lm, camera, nullptr);
  const float deg = 180.0f / 3.14159265f * Fapu::AU;
  EXPECT_NEAR(got.faps[48] * deg, truth.faps[48] * deg, 2.0f);
  EXPECT_NEAR(got.faps[47] * deg, truth.faps[47] * deg, 2.0f);
  EXPECT_NEAR(got.faps[49] * deg, truth.faps[49] * deg, 2.0f);
  EXPECT_NEAR(got.faps[2], 500.0f, 120.0f);
  EXPECT_GT(got.faps[30], 60.0f);
  EXPECT_NEAR(got.translation.z, 0.6f, 0.03f);
  EXPECT_LT(got.rmsError, 0.05f);
  // From neutral landmarks the expression is neutral.
  FittedFace rest = truth;
  for (int n : fittedExpressionFaps()) rest.faps[size_t(n - 1)] = 0.0f;
  const std::vector<glm::vec2> restPts = fitter.project(rest, camera);
  row = 0;
  for (const LandmarkMapping& m : table) {
    if (head().fdpVertex[fdpIndex(m.fdp)] == kOffSurface) continue;
    b(long(row), 0) = restPts[row].x;
    b(long(row), 1) = restPts[row].y;
    ++row;
  }
  const Eigen::MatrixXd R = A.colPivHouseholderQr().solve(b);
  for (int l = 0; l < 68; ++l) lm[size_t(l)] = {float(R(l, 0)), float(R(l, 1))};
  const FittedFace still = fitter.fit(lm, camera, nullptr);
  EXPECT_LT(std::abs(still.faps[2]), 80.0f);
}

// A short cut of a real recording: the face found on the first frame and
// followed, the detector run on few frames, the resting face near neutral.
TEST(Track, FollowsTheRealPersonOnAShortCut) {
  TrackOptions o;
  o.seconds = 4.0;
  const TrackResult r = trackVideo(video("talk_b.mp4").string(), head(), rig(), o);
  EXPECT_EQ(r.frames.size(), 100u);
  EXPECT_EQ(r.stream.frames.size(), 100u);
  EXPECT_NEAR(r.stream.fps, 25.0, 0.01);
  EXPECT_GE(r.summary.tracked, 98);
  EXPECT_LE(r.summary.detections, 5) << "the detector ran on most frames";
  // A man talking to the camera: nearly frontal, his jaw moving.
  std::vector<double> yaw, jaw;
  for (const FapValues& v : r.values) {
    yaw.push_back(v[48] * Fapu::AU * 180.0 / 3.14159265);
    jaw.push_back(v[2]);
  }
  std::sort(yaw.begin(), yaw.end());
  std::sort(jaw.begin(), jaw.end());
  EXPECT_LT(std::abs(yaw[50]), 20.0);
  EXPECT_GT(jaw[95] - jaw[5], 50.0) << "the jaw never moved";
  const fs::path side = scratch("talk_b.track.json");
  writeTrackSidecar(side, r, "talk_b.mp4");
  std::ifstream in(side);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"pixels_per_metre\""), std::string::npos);
  EXPECT_NE(text.find("\"tracked\": 10"), std::string::npos) << text.substr(0, 600);
}

TEST(Track, AVideoWithNoFaceIsAnErrorAfterABoundedSearch) {
  const fs::path path = scratch("noface.mp4");
  writeTestVideo(path, 60);
  TrackOptions o;
  o.noFaceSeconds = 1.0;
  std::string message;
  EXPECT_EQ(errorKindOf([&] { trackVideo(path.string(), head(), rig(), o); }, &message), ErrorKind::InvalidInput);
  EXPECT_NE(message.find("noface.mp4"), std::string::npos) << message;
  EXPECT_NE(message.find("no face in the first 1 s"), std::string::npos) << message;
}

namespace {

// The first `frames` frames of a real recording, each made by `compose` into
// a new frame of its own size, written as a video.
void composeVideo(const fs::path& out, int frames, int w, int h,
                  const std::function<void(const Image8&, Image8&)>& compose) {
  VideoReader reader(video("talk_b.mp4").string());
  VideoSettings s;
  s.width = w;
  s.height = h;
  s.fps = 25;
  VideoWriter writer(out, s, {});
  VideoFrame f;
  for (int i = 0; i < frames && reader.next(f); ++i) {
    Image8 frame(w, h, 200);
    compose(f.image, frame);
    writer.addFrame(std::move(frame));
  }
  writer.finish();
}

}  // namespace

// A hand raised to the chin and mouth (talk_a.mp4, near its end) holds the
// jaw where it is: it does not throw it open.
TEST(Track, AHandOverTheChinDoesNotThrowTheJawOpen) {
  TrackOptions o;
  o.start = 49.6;
  o.seconds = 3.0;
  const TrackResult r = trackVideo(video("talk_a.mp4").string(), head(), rig(), o);
  EXPECT_GE(r.summary.tracked, 70);
  float jaw = 0.0f;
  for (const FapValues& v : r.values) jaw = std::max(jaw, v[2]);
  EXPECT_LT(jaw, 150.0f) << "the jaw opened under the hand";
}

// Two people in view: the one asked for on the first frame is followed,
// never renumbered; and a 4K video is tracked at a working size.
TEST(Track, TheChosenFaceStaysTheSamePersonAndLargeVideoIsTrackedSmaller) {
  const fs::path two = scratch("two.mp4");
  composeVideo(two, 40, 800, 300, [](const Image8& in, Image8& out) {
    for (int y = 0; y < in.height; ++y) {
      std::copy_n(in.at(0, y), size_t(in.width) * 4, out.at(0, y));
      for (int x = 0; x < in.width; ++x) std::copy_n(in.at(in.width - 1 - x, y), 4, out.at(400 + x, y));  // mirrored
    }
  });
  for (int face : {1, 2}) {
    TrackOptions o;
    o.face = face;
    const TrackResult r = trackVideo(two.string(), head(), rig(), o);
    ASSERT_EQ(r.frames.size(), 40u);
    for (const TrackedFrame& f : r.frames) {
      ASSERT_TRUE(f.found);
      const float x = f.landmarks[30].x;  // the nose tip
      EXPECT_TRUE(face == 1 ? x < 400.0f : x > 400.0f) << "face " << face << " moved to x " << x;
    }
  }
  const fs::path big = scratch("big.mp4");
  composeVideo(big, 8, 3840, 2160, [](const Image8& in, Image8& out) {
    for (int y = 0; y < 2160; ++y)
      for (int x = 0; x < 2880; ++x)
        std::copy_n(in.at(x * in.width / 2880, y * in.height / 2160), 4, out.at(480 + x, y));
  });
  const TrackResult r = trackVideo(big.string(), head(), rig());
  EXPECT_EQ(r.source.width, 3840);
  EXPECT_EQ(r.source.workWidth, 640);
  EXPECT_EQ(r.summary.tracked, 8);
}

TEST(Track, AVideoWithoutFramesIsAnError) {
  const fs::path empty = scratch("empty.mkv");
  {
    VideoSettings s;
    s.width = 64;
    s.height = 48;
    VideoWriter w(empty, s, {});
    w.finish();
  }
  std::string message;
  EXPECT_NE(errorKindOf([&] { trackVideo(empty.string(), head(), rig()); }, &message), ErrorKind::Vulkan);
  EXPECT_NE(message.find("empty.mkv"), std::string::npos) << message;
}
