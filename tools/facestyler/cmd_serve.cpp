// facestyler serve: the live head with no display. Other programs drive it
// on the control channel (docs/control.md), and what it says is written as
// it says it: fragmented MP4 or raw frames and PCM (NUT), to a file or a pipe.
#include "commands.h"
#include "control/channel.h"
#include "core/error.h"
#include "gpu/context.h"
#include "live/audio_sink.h"
#include "live/live_head.h"
#include "media/video_writer.h"
#include "pipeline/playable_head.h"
#include "render/talking_head.h"
#include "scene_args.h"
#include "serve/control_session.h"
#include "serve/live_server.h"
#include "speech/speech_animation.h"
#include "track_live.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>

namespace facestyler::cli {

namespace {

struct ServeArgs {
  std::string head = "facestyler-demo/head";
  std::string control, controlToken;
  bool allowRemote = false;
  std::string output;
  std::string format;  // fmp4 | nut ("" by the name: .nut is NUT, else fragmented MP4)
  int width = 640, height = 480, fps = 25;
  std::string voice = "en";
  int rate = 175;
  std::string emotion;
  double seconds = 0.0;
  std::string track, trackOut;
  std::optional<float> focal;
  SceneArgs scene;
};

std::atomic<bool> stopRequested{false};
extern "C" void onStopSignal(int) { stopRequested.store(true); }

int runServe(const GlobalOptions& global, const ServeArgs& a) {
  if (a.width % 2 || a.height % 2)
    throw Error(ErrorKind::InvalidInput, "a video's width and height must be even (" + std::to_string(a.width) + "x" +
                                             std::to_string(a.height) + ")");
  std::string format = a.format;
  if (format.empty()) format = std::filesystem::path(a.output).extension() == ".nut" ? "nut" : "fmp4";
  if (format != "fmp4" && format != "nut")
    throw Error(ErrorKind::InvalidInput, "--format " + format + ": give fmp4 or nut");
  if (a.control.empty() && a.track.empty())
    throw Error(ErrorKind::InvalidInput, "--control is required unless --track drives the head");
  requireBakedHead(a.head);
  const bool toStdout = a.output == "-";
  if (toStdout && a.control == "stdin")
    throw Error(ErrorKind::InvalidInput,
                "--control stdin answers on standard output, which --video-out - fills; "
                "use a socket for one of them");
  serve::LiveServerOptions options;
  options.output = a.output;
  options.container = format;
  options.width = a.width;
  options.height = a.height;
  options.fps = a.fps;
  options.seconds = a.seconds;
  options.stop = &stopRequested;
  options.note = printNote;
  SpeechAnimationOptions animation;
  animation.fps = a.fps;
  if (!a.emotion.empty()) animation.emotion = parseEmotion(a.emotion);
  const int rate = options.sampleRate;
  live::LiveHead head(live::SpeechSession(SpeechOptions{a.voice, a.rate}, animation,
                                          [rate](int) { return std::make_unique<live::ManualSink>(rate); }));
  std::future<PlayableHead> loading = loadPlayableHeadAsync(a.head, cacheNote);
  std::optional<serve::ControlSession> control;  // listening before the GPU starts: a wrong spec fails at once
  if (!a.control.empty())
    control.emplace(control::ChannelOptions{
        .spec = a.control, .tokenFile = a.controlToken, .allowRemote = a.allowRemote, .note = printNote});
  gpu::Context ctx(contextOptions(global));
  const PlayableHead loaded = loading.get();
  TalkingHead scene(ctx, loaded.build.assets, loaded.rig, VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_D32_SFLOAT, 2);
  applySceneArgs(scene, a.scene, a.head);
  // A live track puppeteers the head: its newest pose over the head's own values each frame.
  std::optional<LiveTracker> tracker;
  if (!a.track.empty()) {
    TrackOptions to;
    to.focal = a.focal;
    tracker.emplace(a.track, loaded.build.shape.head, loaded.rig, to);
    options.overlay = [&](size_t, FapValues& values) { tracker->applyTo(values); };
  }
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  const serve::LiveServerStats stats = serveLive(ctx, scene, head, control ? &*control : nullptr, options);
  if (tracker) finishTrack(*tracker, a.track, a.trackOut);
  std::fprintf(stderr,
               "facestyler serve: %zu frames %dx%d at %d fps (%s) in %.2f s on %s; %zu line(s) said; %zu frame(s) "
               "late, the latest by %.3f s\n",
               stats.frames, a.width, a.height, a.fps, format.c_str(), stats.seconds,
               ctx.device().info().properties.deviceName, head.speech().linesSpoken(), stats.lateFrames,
               stats.worstLateness);
  return validationExit(ctx);
}

}  // namespace

Command addServeCommand(CLI::App& app, const GlobalOptions& global) {
  auto a = std::make_shared<ServeArgs>();
  CLI::App* sub = app.add_subcommand(
      "serve", "The live head with no display: driven on a control channel, written as it speaks (MP4 or NUT)");
  sub->add_option("--head", a->head, "Baked head directory (facestyler bake)")->capture_default_str();
  sub->add_option("--control", a->control,
                  "Control channel (docs/control.md): stdin, unix:PATH (mode 0600) or tcp:127.0.0.1:PORT (a token "
                  "first); required unless --track drives the head");
  sub->add_option("--control-token", a->controlToken,
                  "TCP: the token's file (read if it exists, else made, mode 0600); default "
                  "$XDG_RUNTIME_DIR/facestyler-control-PORT.token");
  sub->add_flag("--allow-remote", a->allowRemote,
                "TCP: listen on an address other than loopback (a token still needed)");
  sub->add_option("--video-out", a->output,
                  "Where the stream goes: a file (.mp4, or .nut for raw frames), or - for standard output")
      ->required();
  sub->add_option("--format", a->format, "fmp4 (fragmented H.264 + AAC) or nut (raw YUV 4:2:0 + 16-bit PCM)");
  sub->add_option("--width", a->width, "Video width (even)")->check(CLI::Range(16, 4096))->capture_default_str();
  sub->add_option("--height", a->height, "Video height (even)")->check(CLI::Range(16, 4096))->capture_default_str();
  sub->add_option("--fps", a->fps, "Frames per second")->check(CLI::Range(1, 60))->capture_default_str();
  sub->add_option("--voice", a->voice, "The voice of lines that name none (see say --voices)")->capture_default_str();
  sub->add_option("--rate", a->rate, "Speaking rate, words per minute")
      ->check(CLI::Range(80, 450))
      ->capture_default_str();
  sub->add_option("--emotion", a->emotion, "The head's expression: joy|sadness|anger|fear|disgust|surprise[:0..1]");
  addTrackOptions(sub, a->track, a->trackOut, a->focal);
  sub->add_option("--seconds", a->seconds, "Stop after this long (default: until a client quits)")
      ->check(CLI::Range(0.0, 1e6));
  addSceneOptions(sub, a->scene);
  sub->footer(
      "Examples:\n  facestyler serve --head me/head --control unix:/tmp/head.sock --video-out live.mp4\n  facestyler "
      "serve --head me/head --track v4l2:/dev/video0 --video-out live.mp4");
  return {sub, [&global, a] { return runServe(global, *a); }};
}

}  // namespace facestyler::cli
