// facestyler reenact: a baked head re-performs a video (tracked here), with the
// video's own sound; side by side with the source frame on request.
#include "commands.h"
#include "gpu/context.h"
#include "image/image_io.h"
#include "media/video_writer.h"
#include "pipeline/playable_head.h"
#include "pipeline/reenact.h"
#include "progress.h"
#include "render/talking_head.h"
#include "scene_args.h"
#include "track/video_track.h"

#include <cstdio>
#include <memory>
#include <optional>

namespace facestyler::cli {

namespace {

struct ReenactArgs {
  std::string video;
  std::string head = "facestyler-demo/head";
  std::string output;
  bool sideBySide = false;
  std::optional<int> face;
  std::optional<float> focal;
  int maxSide = 640;
  double seconds = 0.0;
  std::string frames;
  size_t every = 25;
  SceneArgs scene;
};

int runReenact(const GlobalOptions& global, const ReenactArgs& a) {
  requireBakedHead(a.head);
  checkVideoName(a.output);
  std::future<PlayableHead> loading = loadPlayableHeadAsync(a.head, cacheNote);
  const PlayableHead loaded = loading.get();
  TrackOptions options;
  options.face = a.face;
  options.focal = a.focal;
  options.workSide = a.maxSide;
  options.seconds = a.seconds;
  ProgressBar bar;
  options.progress = [&](long long frames, long long total) {
    if (total > 0) bar.update("tracking", double(frames) / double(total));
  };
  const TrackResult track = trackVideo(a.video, loaded.build.shape.head, loaded.rig, options);
  for (const std::string& n : track.notes) printNote(n);
  gpu::Context ctx(contextOptions(global));
  TalkingHead scene(ctx, loaded.build.assets, loaded.rig, VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_D32_SFLOAT, 2);
  applySceneArgs(scene, a.scene, a.head);
  ReenactOptions ro;
  ro.layout = a.sideBySide ? ReenactLayout::SideBySide : ReenactLayout::Head;
  ro.progress = [&](size_t f, size_t n) { bar.update("rendering", double(f) / double(std::max<size_t>(n, 1))); };
  if (!a.frames.empty()) {
    std::filesystem::create_directories(a.frames);
    ro.onFrame = [&](size_t f, const Image8& image) {
      if (f % a.every) return;
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05zu.png", f);
      saveImage(std::filesystem::path(a.frames) / name, image);
    };
  }
  const ReenactTimes t = writeReenactment(ctx, scene, track, a.video, a.output, ro);
  bar.finish();
  const double length = double(t.frames) / track.source.fps;
  char sound[64] = "";
  if (t.soundSeconds > 0) std::snprintf(sound, sizeof sound, ", with its sound (%.1f s)", t.soundSeconds);
  std::printf(
      "%s: %zu frames at %dx%d, %.1f s of %s re-performed by %s; tracked in %.2f s, all in %.2f s (%.1fx "
      "realtime)%s\n",
      a.output.c_str(), t.frames, t.width, t.height, length, a.video.c_str(), a.head.c_str(), track.summary.wallSeconds,
      track.summary.wallSeconds + t.totalSeconds, length / std::max(track.summary.wallSeconds + t.totalSeconds, 1e-6),
      sound);
  return validationExit(ctx);
}

}  // namespace

Command addReenactCommand(CLI::App& app, const GlobalOptions& global) {
  auto a = std::make_shared<ReenactArgs>();
  CLI::App* sub = app.add_subcommand("reenact", "A baked head re-performs a video of a face (tracked), with its sound");
  sub->add_option("video", a->video, "The video to re-perform (any FFmpeg reads)")->required();
  sub->add_option("--head", a->head, "Baked head directory (facestyler bake)")->capture_default_str();
  sub->add_option("-o,--output", a->output, "The video to write (.mp4, .mkv, .mov)")->required();
  sub->add_flag("--side-by-side", a->sideBySide, "The source frame on the left, the head on the right");
  sub->add_option("--face", a->face, "Which face to follow, numbered left to right on the first frame with faces")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--focal", a->focal, "The camera's focal length in image heights (default 1.2, a webcam's)")
      ->check(CLI::Range(0.1f, 100.0f));
  sub->add_option("--max-side", a->maxSide, "Track and render at most this many pixels on the frame's longer side")
      ->check(CLI::Range(64, 4096))
      ->capture_default_str();
  sub->add_option("--seconds", a->seconds, "Re-perform this much of the video (default: all)")
      ->check(CLI::Range(0.0, 1e6));
  sub->add_option("--frames", a->frames, "Also write every Nth frame (--every) as PNG into this folder");
  sub->add_option("--every", a->every, "With --frames: every Nth frame")->check(CLI::Range(size_t(1), size_t(100000)));
  addSceneOptions(sub, a->scene);
  sub->footer("Examples:\n  facestyler reenact talk.mp4 --head facestyler-demo/head -o talk_head.mp4 --side-by-side");
  return {sub, [&global, a] { return runReenact(global, *a); }};
}

}  // namespace facestyler::cli
