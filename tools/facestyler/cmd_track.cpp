// facestyler track: a video or a webcam to an MPEG-4 FAP stream (and the
// head's position per frame in a sidecar; ARKit curves on request).
#include "animation/animation_rig.h"
#include "commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "export/avatar_shapes.h"
#include "fap/fap_file.h"
#include "image/image_io.h"
#include "pipeline/playable_head.h"
#include "progress.h"
#include "track/video_track.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>

namespace facestyler::cli {

namespace {

struct TrackArgs {
  std::string video;
  std::string output;
  std::string arkitCurves;
  std::string head;
  std::optional<int> face;
  std::optional<float> focal;
  double start = 0.0;
  double seconds = 0.0;
  int maxSide = 640;
  bool noGaze = false;
  std::string overlay;
  int overlayEvery = 25;
};

std::atomic<bool> stopRequested{false};
extern "C" void requestStop(int) { stopRequested.store(true); }

// OUT.fap -> OUT.track.json
std::filesystem::path sidecarFor(const std::filesystem::path& fap) {
  std::filesystem::path p = fap;
  p.replace_extension(".track.json");
  return p;
}

int runTrack(const TrackArgs& a) {
  const std::filesystem::path out(a.output);
  if (out.extension() != ".fap")
    throwFileError(ErrorKind::InvalidInput, a.output, "the FAP stream's name must end in .fap");
  if (!a.arkitCurves.empty()) {
    const std::string ext = std::filesystem::path(a.arkitCurves).extension().string();
    if (ext != ".csv" && ext != ".json")
      throwFileError(ErrorKind::InvalidInput, a.arkitCurves, "the curves' file must end in .csv or .json");
  }
  std::optional<PlayableHead> baked;
  GenericHead generic;
  if (!a.head.empty()) {
    requireBakedHead(a.head);
    baked = loadPlayableHead(makeHumanHead(), a.head);
  } else {
    generic = makeHumanHead();
  }
  const GenericHead& head = baked ? baked->build.shape.head : generic;
  const AnimationRig rig = baked ? baked->rig : buildAnimationRig(generic);

  TrackOptions options;
  options.face = a.face;
  options.focal = a.focal;
  options.start = a.start;
  options.seconds = a.seconds;
  options.workSide = a.maxSide;
  options.gaze = !a.noGaze;
  options.stop = &stopRequested;
  if (!a.overlay.empty()) {
    std::filesystem::create_directories(a.overlay);
    options.overlayEvery = a.overlayEvery;
    options.overlay = [&](long long frame, const Image8& image) {
      char name[32];
      std::snprintf(name, sizeof name, "track_%05lld.png", frame);
      saveImage(std::filesystem::path(a.overlay) / name, image);
    };
  }
  ProgressBar bar;
  options.progress = [&](long long frames, long long total) {
    if (total > 0) bar.update("tracking", double(frames) / double(total));
  };
  // A webcam has no end: SIGINT or SIGTERM ends the track, and it is written whole.
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  TrackResult r = trackVideo(a.video, head, rig, options);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  bar.finish();
  for (const std::string& n : r.notes) printNote(n);

  if (!a.arkitCurves.empty())
    writeAtomically(a.arkitCurves,
                    [&](const std::filesystem::path& tmp) { writeArkitCurves(tmp, r.stream, ArkitFit(head, rig)); });
  writeTrackSidecar(sidecarFor(out), r, a.video);
  writeFap(out, r.stream);

  const TrackSummary& s = r.summary;
  const double length = double(r.stream.frames.size()) / r.source.fps;
  std::printf(
      "%s: %lld frames (%dx%d at %.2f fps, tracked at %dx%d): %lld tracked (%.1f%%), lost %lld times, found "
      "again %lld times, mouth hidden in %lld; detector ran %lld times\n",
      a.video.c_str(), s.frames, r.source.width, r.source.height, r.source.fps, r.source.workWidth, r.source.workHeight,
      s.tracked, 100.0 * double(s.tracked) / double(std::max(s.frames, 1LL)), s.lost, s.foundAgain, s.mouthHidden,
      s.detections);
  std::printf("%s: %zu FAP frames; %.1f s of video in %.2f s (%.1fx realtime); filter delay %.0f ms; sidecar %s\n",
              a.output.c_str(), r.stream.frames.size(), length, s.wallSeconds,
              s.wallSeconds > 0 ? length / s.wallSeconds : 0.0, 1000.0 * r.filterDelaySeconds,
              sidecarFor(out).string().c_str());
  return 0;
}

}  // namespace

Command addTrackCommand(CLI::App& app, const GlobalOptions&) {
  auto a = std::make_shared<TrackArgs>();
  CLI::App* sub = app.add_subcommand(
      "track",
      "Track a face in a video or a webcam into an MPEG-4 FAP stream (head pose, jaw, lips, brows, blinks, gaze)");
  sub->add_option("video", a->video,
                  "A video file FFmpeg reads, an image sequence (frames/%05d.png), or a device: "
                  "v4l2:/dev/video0 (a webcam), lavfi:GRAPH (a generated source)")
      ->required();
  sub->add_option("-o,--output", a->output,
                  "The FAP stream to write (OUT.fap; the head's position goes to OUT.track.json)")
      ->required();
  sub->add_option("--arkit-curves", a->arkitCurves, "Also write the 52 ARKit weights per frame (.csv or .json)");
  sub->add_option("--head", a->head, "Fit in this baked head's rig (default: the generic head's)");
  sub->add_option("--face", a->face, "Which face to follow, numbered left to right on the first frame with faces")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--focal", a->focal, "The camera's focal length in image heights (default 1.2, a webcam's)")
      ->check(CLI::Range(0.1f, 100.0f));
  sub->add_option("--start", a->start, "Begin this many seconds into the source")->check(CLI::Range(0.0, 1e6));
  sub->add_option("--seconds", a->seconds, "Track this much of the source (a webcam: until then, or SIGINT)")
      ->check(CLI::Range(0.0, 1e6));
  sub->add_option("--max-side", a->maxSide, "Track at most this many pixels on the frame's longer side")
      ->check(CLI::Range(64, 8192))
      ->capture_default_str();
  sub->add_option(
      "--overlay", a->overlay,
      "Write frames with the landmarks (red) and the fitted head's points (green) as PNGs into this folder");
  sub->add_option("--overlay-every", a->overlayEvery, "Every Nth frame to --overlay")->check(CLI::Range(1, 100000));
  sub->add_flag("--no-gaze", a->noGaze, "Leave the eyeballs still (no pupil search)");
  sub->footer(
      "Examples:\n  facestyler track talk.mp4 -o talk.fap\n"
      "  facestyler track v4l2:/dev/video0 -o live.fap --seconds 30 --arkit-curves live.csv");
  return {sub, [a] { return runTrack(*a); }};
}

}  // namespace facestyler::cli
