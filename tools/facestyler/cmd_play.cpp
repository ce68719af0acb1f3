// facestyler play: a FAP stream on a baked head, headless: PNG frames or measurements.
#include "animation/animation_rig.h"
#include "commands.h"
#include "scene_args.h"
#include "core/error.h"
#include "fap/fap_file.h"
#include "gpu/context.h"
#include "image/image_io.h"
#include "pipeline/head_builder.h"
#include "pipeline/playable_head.h"
#include "core/statistics.h"
#include "pipeline/headless_player.h"
#include "render/talking_head.h"
#include "core/atomic_file.h"
#include "media/animated_webp.h"
#include "media/video_writer.h"
#include "fap/fap_sequencer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

namespace facestyler::cli {

namespace {

struct PlayArgs {
  std::string head = "facestyler-demo/head";
  std::string fap;
  std::string output;
  std::string video;
  size_t frames = 0;
  size_t every = 1;
  uint32_t width = 1280, height = 720;
  bool smooth = false;
  float turn = 0.0f;
  SceneArgs scene;
};

int runPlay(const GlobalOptions& global, const PlayArgs& a) {
  requireBakedHead(a.head);
  const FapStream stream = readFap(a.fap);  // a bad file fails before any work
  for (const std::string& n : stream.notes) printNote(n);
  std::future<PlayableHead> loading = loadPlayableHeadAsync(a.head, cacheNote);  // while Vulkan starts
  gpu::Context ctx(contextOptions(global));
  const PlayableHead loaded = loading.get();
  const HeadBuild& build = loaded.build;
  const AnimationRig& rig = loaded.rig;
  TalkingHead scene(ctx, build.assets, rig, VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_D32_SFLOAT, 2);
  scene.options().textured = !a.smooth;
  applySceneArgs(scene, a.scene, a.head);
  PlayOptions options;
  options.width = a.width;
  options.height = a.height;
  options.frames = a.frames;
  size_t written = 0;
  if (!a.output.empty()) {
    std::filesystem::create_directories(a.output);
    options.readBack = true;
    options.onFrame = [&](size_t f, const Image8& image) {
      if (f % a.every) return;
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05zu.png", f);
      saveImage(std::filesystem::path(a.output) / name, image);
      ++written;
    };
  }
  const bool webp = !a.video.empty() && isAnimatedWebpName(a.video);
  if (!a.video.empty() && !webp) checkVideoName(a.video);
  // --turn: the camera swings from one side to the other and back over the frames played.
  const size_t played = a.frames ? a.frames : stream.frames.size();
  const float baseYaw = scene.camera().yaw;
  FapSequencer sequencer(stream);
  const auto next = [&](size_t f, FapValues& values) {
    if (f >= played) return false;
    values = sequencer.values(f);
    if (a.turn != 0.0f)
      scene.camera().yaw =
          baseYaw + glm::radians(a.turn) * float(std::sin(2.0 * std::numbers::pi * double(f) / double(played)));
    return true;
  };
  PlayStats stats;
  auto play = [&](const std::function<void(const Image8&)>& sink) {
    if (sink) {
      options.readBack = true;
      auto pngs = options.onFrame;
      options.onFrame = [&, pngs](size_t f, const Image8& image) {
        if (pngs) pngs(f, image);
        sink(image);
      };
    }
    stats = playHeadless(ctx, scene, next, options);
  };
  if (a.video.empty()) {
    play(nullptr);
  } else if (webp) {
    AnimatedWebpSettings ws;
    ws.width = int(a.width);
    ws.height = int(a.height);
    ws.fps = stream.fps > 0 ? stream.fps : 25.0;
    AnimatedWebpWriter writer(a.video, ws);  // written atomically by finish()
    play([&](const Image8& image) { writer.addFrame(image); });
    writer.finish();
  } else {
    if (a.width % 2 || a.height % 2) throw Error(ErrorKind::InvalidInput, "--video needs an even --width and --height");
    VideoSettings vs;
    vs.width = int(a.width);
    vs.height = int(a.height);
    vs.fps = std::max(1, int(std::lround(stream.fps)));
    writeAtomically(a.video, [&](const std::filesystem::path& tmp) {
      VideoWriter writer(tmp, vs, {});
      play([&](const Image8& image) { writer.addFrame(image); });
      writer.finish();
    });
  }
  // Submit-to-submit intervals show the rate once frames overlap in flight; a
  // handful of frames is timed whole (the first ones only record and submit).
  const double frameMs = stats.frameMs.size() >= 10
                             ? median(stats.frameMs)
                             : stats.totalSeconds * 1000.0 / double(std::max<size_t>(stats.frameMs.size(), 1));
  std::printf("%zu frames of %s at %ux%u on %s: %s%.2f ms/frame (%.1f fps), CPU animation %.3f ms, GPU %.2f ms%s\n",
              stats.frameMs.size(), a.fap.c_str(), a.width, a.height, ctx.device().info().properties.deviceName,
              stats.frameMs.size() >= 10 ? "median " : "", frameMs, frameMs > 0 ? 1000.0 / frameMs : 0.0,
              median(stats.cpuMs), median(stats.gpuMs),
              written ? (", " + std::to_string(written) + " PNG frames written").c_str() : "");
  return validationExit(ctx);
}

}  // namespace

Command addPlayCommand(CLI::App& app, const GlobalOptions& global) {
  auto a = std::make_shared<PlayArgs>();
  CLI::App* sub = app.add_subcommand("play", "Play a FAP file on a baked head without a window (PNG frames or timing)");
  sub->add_option("fap", a->fap, "MPEG-4 FAP file")->required();
  sub->add_option("--head", a->head, "Baked head directory (facestyler bake)")->capture_default_str();
  sub->add_option("-o,--output", a->output, "Write PNG frames into this directory");
  sub->add_option(
      "--video", a->video,
      "Write the frames as a video (.mp4, .mkv, .mov; H.264 at the stream's rate) or an animated WebP (.webp)");
  sub->add_option("--turn", a->turn, "Swing the camera this many degrees to each side and back over the frames")
      ->check(CLI::Range(-90.0f, 90.0f));
  sub->add_option("--every", a->every, "Write every Nth frame")->check(CLI::Range(size_t(1), size_t(100000)));
  sub->add_option("--frames", a->frames, "Frames to play (0 = the stream once; more loops it)");
  sub->add_option("--width", a->width, "Width")->check(CLI::Range(16, 8192));
  sub->add_option("--height", a->height, "Height")->check(CLI::Range(16, 8192));
  sub->add_flag("--smooth", a->smooth, "Untextured, smooth-shaded head");
  addSceneOptions(sub, a->scene);
  sub->footer(
      "Examples:\n"
      "  facestyler play talk.fap --head me/head -o frames/ --every 5\n"
      "  facestyler play talk.fap --head me/head --video talk.webp --width 320 --height 320 --turn 30");
  return {sub, [&global, a] { return runPlay(global, *a); }};
}

}  // namespace facestyler::cli
