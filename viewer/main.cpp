// facestyler-viewer: the talking head in a window. GLFW + Vulkan swapchain;
// the engine records the scene (blurred environment, animated head, hair,
// eyes) into each swapchain image.
//
// Keys: space pause, left/right single step, +/- speed, L loop, T textured,
// E environment, B / shift-B blur, I light (photo, studio, flat), S screenshot, R reset camera, Enter type a
// line for the head to say (Enter speaks it, Esc cancels), Esc quit.
// Mouse: drag to orbit, wheel to zoom.
#include "cli_help.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/program.h"
#include "core/extent_list.h"
#include "fap/fap_file.h"
#include "fap/synthetic_stream.h"
#include "gpu/context.h"
#include "gpu/render_pass.h"
#include "lighting/sh.h"
#include "pipeline/playable_head.h"
#include "render/talking_head.h"
#include "core/statistics.h"
#include "track/live_tracker.h"
#include "audio_output.h"
#include "controls.h"
#include "fps_overlay.h"
#include "playback.h"
#include "serve/control_session.h"
#include "shell.h"
#include "window_bench.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

namespace facestyler::viewer {
namespace {

struct Options {
  int width = 1280;
  int height = 720;
  long frames = 0;                // 0 = run until closed
  int resizeEvery = 0;            // frames between synthetic resizes (tests)
  long screenshotFrame = -1;      // take a screenshot at this frame (tests), as the S key does
  std::vector<VkExtent2D> bench;  // --bench: measure these window sizes, then quit
  long benchFrames = 300;
  std::string benchJson;
  std::string head = "facestyler-demo/head";
  std::string fap;
  std::string environment;  // a file, or "photo": the head's photograph without the person
  std::string light = "photo";
  bool headOnly = false;
  float blur = 8.0f;
  float speed = 1.0f;
  std::string device;
  bool validation = false;
  std::string say;    // --say: speak this at start
  std::string audio;  // --audio: play this recording at start, --say (or --text) its transcript
  SpeechOptions voice;
  std::string emotion;
  bool quitAfterSpeech = false;
  std::string track,
      trackOut;  // --track SOURCE (a webcam, a generated source, a file at its own rate), --track-out F.fap
  std::optional<float> focal;  // --focal: the tracked camera's, in image heights
  std::string control;         // --control: stdin | unix:PATH | tcp:127.0.0.1:PORT
  std::string controlToken;    // --control-token: TCP's token file
  bool allowRemote = false;
  std::string reportJson;  // --report-json: the run's timings (benches)
};

using Clock = std::chrono::steady_clock;

Program program("facestyler-viewer");
void note(const std::string& n) { program.note(n); }

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Records the frame into its acquired image: the scene with the frame-rate
// overlay, or (the bench's present-only ceiling) just a clear. Ends outside the pass.
void recordFrame(ShellFrame& f, Presenter& presenter, TalkingHead& scene, FpsOverlay& overlay, bool withScene) {
  if (withScene) {
    gpu::ImageState depthState = gpu::state::Undefined;
    overlay.recordUpload(f.cmd);
    scene.begin(f.cmd, f.extent, f.color, {presenter.depth().get(), presenter.depth().view(), &depthState},
                kSceneBackground);
    scene.draw(f.cmd, f.slot, f.extent);
    overlay.draw(f.cmd, f.extent);
  } else {
    gpu::beginPass(f.cmd, f.extent, f.color, {}, kSceneBackground);
  }
  vkCmdEndRendering(f.cmd);
}

// --bench: the windowed rate and the present-only ceiling at each size, then quit.
int runBench(const Options& options, WindowShell& shell, TalkingHead& scene, FpsOverlay& overlay,
             const FapStream& stream) {
  FapSequencer sequencer(stream);
  WindowBenchHooks hooks{
      [&](ShellFrame& f, bool withScene) { recordFrame(f, shell.presenter(), scene, overlay, withScene); },
      [&](uint32_t slot, size_t f) { scene.head().update(slot, sequencer.values(f % stream.frames.size())); }};
  const auto rows = runWindowBench(shell, options.bench, options.benchFrames, hooks);
  Swapchain& swapchain = shell.swapchain();
  const VkPresentModeKHR mode = swapchain.presentMode();
  const std::string modeName = mode == VK_PRESENT_MODE_IMMEDIATE_KHR ? "immediate"
                               : mode == VK_PRESENT_MODE_MAILBOX_KHR ? "mailbox"
                                                                     : "fifo";
  gpu::Context& ctx = shell.context();
  if (!options.benchJson.empty())
    writeFileAtomically(options.benchJson, windowBenchJson(rows, ctx.device().info().properties.deviceName, modeName,
                                                           swapchain.imageCount(), options.benchFrames));
  shell.waitIdle();
  return ctx.validationLog().exitCode();  // (each message was echoed as it came)
}

// Keys and mouse acting on the scene (the playback's keys go to Playback).
void applyToScene(const Actions& a, TalkingHead& scene) {
  if (a.toggleTextured) scene.options().textured = !scene.options().textured;
  if (a.toggleEnvironment) scene.options().environment = !scene.options().environment;
  if (a.nextLight) {
    const LightMode m = scene.head().lightMode();
    scene.head().setLightMode(m == LightMode::Photo    ? LightMode::Studio
                              : m == LightMode::Studio ? LightMode::Flat
                                                       : LightMode::Photo);
  }
  if (a.blurDelta != 0.0f) scene.environment().setBlurRadius(scene.environment().blurRadius() + a.blurDelta);
  OrbitCamera& camera = scene.camera();
  if (a.resetCamera) camera = OrbitCamera{};
  camera.yaw += a.orbitYaw;
  camera.pitch = std::clamp(camera.pitch + a.orbitPitch, -1.2f, 1.2f);
  if (a.zoomSteps != 0.0) camera.zoom = std::clamp(camera.zoom * float(std::pow(1.1, a.zoomSteps)), 0.3f, 5.0f);
}

struct RunTimes {
  long frames = 0;
  double seconds = 0.0;
  double firstFrame = 0.0;     // since the process started
  std::vector<int> perSecond;  // frames presented in each whole second of the run
};

nlohmann::json secondsJson(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(std::round(x * 1e5) / 1e5);
  return a;
}

void report(const Options& options, gpu::Context& ctx, TalkingHead& scene, const Playback& playback, const RunTimes& t,
            const serve::ControlSession* control) {
  const char* device = ctx.device().info().properties.deviceName;
  std::FILE* out = options.control == "stdin" ? stderr : stdout;  // standard output carries the events then
  std::fprintf(
      out,
      "%ld frames in %.2f s (%.1f fps) on %s; environment blurred %llu time(s); first frame presented %.3f s after "
      "start\n",
      t.frames, t.seconds, double(t.frames) / t.seconds, device,
      static_cast<unsigned long long>(scene.environment().preparedCount()), t.firstFrame);
  const live::SpeechSession& speech = playback.speech();
  const auto* audio = dynamic_cast<const AudioOutput*>(speech.sink());
  const std::string driver = audio && audio->available() ? audio->driver() : "none";
  const double firstAudio = playback.firstAudioSeconds().value_or(-1.0);
  if (speech.linesSpoken())
    std::fprintf(out,
                 "spoke %zu line(s) through %s; first audio %.3f s after start, %.3f s after the first frame; "
                 "last line: %zu samples, frames up to %zu of %zu shown on its audio clock\n",
                 speech.linesSpoken(), driver == "none" ? "no device (silently)" : driver.c_str(), firstAudio,
                 firstAudio - t.firstFrame, playback.lastLineSamples(), playback.lastLineFrameShown(),
                 playback.lastLineFrames());
  if (options.reportJson.empty()) return;
  nlohmann::json j = {{"device", device},
                      {"frames", t.frames},
                      {"seconds", t.seconds},
                      {"first_frame_s", t.firstFrame},
                      {"lines_spoken", speech.linesSpoken()}};
  if (speech.linesSpoken()) {
    j["audio_driver"] = driver;
    j["first_audio_s"] = firstAudio;
    j["first_audio_after_first_frame_s"] = firstAudio - t.firstFrame;
    j["pieces_joined"] = speech.stats().piecesJoined;
    j["silence_inserted_s"] = speech.stats().silenceInserted;
    j["longest_silence_s"] = speech.stats().longestSilence;
  }
  j["frames_per_second"] = t.perSecond;
  if (control)
    j["control"] = {{"say_to_sound_s", secondsJson(control->times().sayToSound)},
                    {"say_to_screen_s", secondsJson(control->times().sayToScreen)},
                    {"stop_to_screen_s", secondsJson(control->times().stopToScreen)},
                    {"stop_to_silence_s", secondsJson(control->times().stopToSilence)},
                    {"stop_frames", control->times().stopFrames}};
  writeFileAtomically(options.reportJson, j.dump(2) + "\n");
}

// The frame loop: input, the playback's clock, the control channel, one frame
// drawn and presented, until the window closes or the run's end.
RunTimes runFrames(const Options& options, WindowShell& shell, TalkingHead& scene, FpsOverlay& overlay,
                   Playback& playback, serve::ControlSession* controlSession, LiveTracker* tracker) {
  Window& window = shell.window();
  Presenter& presenter = shell.presenter();
  Controls controls(window);
  RunTimes times;
  const auto start = Clock::now();
  auto lastTick = start, lastTitle = start;
  long framesSinceTitle = 0;
  for (long& frame = times.frames; !window.shouldClose() && (options.frames == 0 || frame < options.frames);) {
    window.poll();
    if (options.resizeEvery && frame % options.resizeEvery == options.resizeEvery - 1)
      window.requestSize(frame / options.resizeEvery % 2 ? options.width : options.width / 2 + 37,
                         frame / options.resizeEvery % 2 ? options.height : options.height / 2 + 11);
    presenter.followWindow();
    const Actions actions = controls.poll();
    if (actions.quit) break;
    if (actions.say) playback.say(*actions.say);
    playback.apply(actions);
    applyToScene(actions, scene);
    const auto now = Clock::now();
    playback.advance(std::chrono::duration<double>(now - lastTick).count());
    lastTick = now;

    bool quitting = false;
    const bool drawn = shell.frame([&](ShellFrame& f) {
      // The control channel last of all before the frame is drawn: a stop is on this frame, not the next.
      quitting = controlSession && !controlSession->poll(playback.live(), scene,
                                                         std::chrono::duration<double>(Clock::now() - start).count());
      FapValues values = playback.values(std::chrono::duration<double>(now - start).count(), scene.camera());
      if (tracker) tracker->applyTo(values);  // a live face puppeteers the head
      scene.head().update(f.slot, values);
      recordFrame(f, presenter, scene, overlay, true);
      if (actions.screenshot || frame == options.screenshotFrame)
        f.screenshot = "facestyler_screenshot_" + std::to_string(frame) + ".png";
    });
    if (!drawn) continue;
    if (controlSession) controlSession->presented(Clock::now());
    if (frame == 0) times.firstFrame = secondsSince(processStart());
    const auto second = size_t(secondsSince(start));
    if (times.perSecond.size() <= second) times.perSecond.resize(second + 1, 0);
    ++times.perSecond[second];
    playback.afterPresent(
        note, !options.say.empty() || !options.audio.empty());  // a line's sound starts once the head is on screen
    if (quitting || (options.quitAfterSpeech && playback.speechDone())) break;
    ++frame;
    ++framesSinceTitle;
    if (controls.typing()) {
      window.setTitle("Face Styler - say: " + controls.typed() + "_  (Enter speaks, Esc cancels)");
    } else if (now - lastTitle > std::chrono::milliseconds(500)) {
      const double fps = double(framesSinceTitle) / std::chrono::duration<double>(now - lastTitle).count();
      char fpsText[32];
      std::snprintf(fpsText, sizeof fpsText, "%.0f fps", fps);
      window.setTitle("Face Styler - " + std::string(fpsText) + " - " + playback.status());
      overlay.setFps(fps);
      lastTitle = now;
      framesSinceTitle = 0;
    }
  }
  shell.waitIdle();
  times.seconds = secondsSince(start);
  return times;
}

int run(const Options& options) {
  requireBakedHead(options.head);
  // Without a FAP file: the built-in talking stream (visemes, expressions, blinks, head motion).
  FapStream stream = options.fap.empty() ? syntheticTalkStream() : readFap(options.fap);
  for (const std::string& n : stream.notes) note(n);
  SpeechAnimationOptions speechAnimation;
  if (!options.emotion.empty()) speechAnimation.emotion = parseEmotion(options.emotion);
  Playback playback(std::move(stream), options.speed, live::SpeechSession(options.voice, speechAnimation, [](int rate) {
                      return std::make_unique<AudioOutput>(rate);
                    }));
  if (!options.say.empty() || !options.audio.empty())
    playback.say(options.say, options.audio);  // made while the window and Vulkan start
  std::future<PlayableHead> loading = loadPlayableHeadAsync(options.head, program.cacheNote());  // likewise

  std::optional<serve::ControlSession> controlSession;  // listening before the window opens: a wrong spec fails at once
  if (!options.control.empty()) {
    controlSession.emplace(control::ChannelOptions{
        .spec = options.control, .tokenFile = options.controlToken, .allowRemote = options.allowRemote, .note = note});
    if (options.fap.empty()) playback.listen();  // the idle head until a client speaks, not the built-in stream
  }
  WindowShell shell({.width = options.width,
                     .height = options.height,
                     .device = options.device,
                     .validation = options.validation,
                     .note = program.cacheNote()});
  gpu::Context& ctx = shell.context();
  const PlayableHead loaded = loading.get();
  const VkFormat colorFormat = shell.swapchain().format();
  TalkingHead scene(ctx, loaded.build.assets, loaded.rig, colorFormat, Presenter::kDepthFormat, Presenter::kInFlight);
  if (!options.environment.empty()) scene.environment().load(environmentFile(options.environment, options.head));
  scene.head().setLightMode(lightModeFromName(options.light));
  scene.options().bust = !options.headOnly;
  scene.environment().setBlurRadius(options.blur);
  FpsOverlay overlay(ctx, colorFormat, Presenter::kDepthFormat);
  if (!options.bench.empty()) return runBench(options, shell, scene, overlay, playback.stream());

  std::optional<LiveTracker> tracker;
  if (!options.track.empty()) {
    TrackOptions to;
    to.focal = options.focal;
    tracker.emplace(options.track, loaded.build.shape.head, loaded.rig, to);
    if (options.fap.empty()) playback.listen();  // the idle head under the tracked face
  }
  const RunTimes times = runFrames(options, shell, scene, overlay, playback,
                                   controlSession ? &*controlSession : nullptr, tracker ? &*tracker : nullptr);
  if (tracker) {
    // A source that went away was noted; the viewer stayed up. The stream is written whole.
    tracker->stop();
    if (const std::string e = tracker->error(); !e.empty()) note("the track stopped: " + e);
    const std::vector<double> d = tracker->delaysMs();
    std::fprintf(stderr, "track of %s: %lld frames; delay from arrival to the head drawn p50 %.1f ms, p95 %.1f ms\n",
                 options.track.c_str(), tracker->framesTracked(), percentile(d, 0.5), percentile(d, 0.95));
    if (!options.trackOut.empty()) {
      if (tracker->framesTracked() > 0) writeFap(options.trackOut, tracker->stream());
      else
        note(options.trackOut + ": no frame was tracked before the viewer closed: nothing written");
    }
  }
  report(options, ctx, scene, playback, times, controlSession ? &*controlSession : nullptr);
  return ctx.validationLog().exitCode();  // (each message was echoed as it came)
}

}  // namespace
}  // namespace facestyler::viewer

namespace {

int runMain(int argc, char** argv) {
  facestyler::viewer::Options options;
  CLI::App app{"Face Styler viewer: plays MPEG-4 FAP animation on a baked head"};
  app.add_option("--head", options.head, "Baked head directory (facestyler bake / demo)")->capture_default_str();
  app.add_option("--fap", options.fap, "MPEG-4 FAP file to play, looped (default: a built-in talking stream)");
  app.add_option(
      "--environment", options.environment,
      "Background image (any format OpenImageIO reads), or 'photo': the head's own photograph without the person");
  app.add_option("--light", options.light, "Light on the head: photo (the photograph's own), studio or flat (key I)")
      ->check([](const std::string& name) {
        try {
          facestyler::lightModeFromName(name);
          return std::string();
        } catch (const facestyler::Error& e) {
          return std::string(e.what());
        }
      })
      ->capture_default_str();
  app.add_flag("--head-only", options.headOnly, "The head alone, without the neck and shoulders");
  app.add_option("--blur", options.blur, "Background blur radius in pixels")->check(CLI::Range(0.0f, 200.0f));
  app.add_option("--speed", options.speed, "Playback speed factor")->check(CLI::Range(0.05f, 20.0f));
  app.add_option("--width", options.width, "Window width")->check(CLI::Range(64, 16384));
  app.add_option("--height", options.height, "Window height")->check(CLI::Range(64, 16384));
  app.add_option("--frames", options.frames, "Quit after this many frames (0 = run until closed)");
  app.add_option("--resize-every", options.resizeEvery, "Resize the window every N frames (testing)");
  app.add_option("--screenshot-frame", options.screenshotFrame, "Save a screenshot at this frame (testing)");
  app.add_option("--device", options.device, "Vulkan device: index or part of its name");
  std::string bench;
  app.add_option("--bench", bench,
                 "Measure the windowed frame rate and the display's present-only ceiling at these window sizes "
                 "(e.g. 800x600,1280x720), then quit");
  app.add_option("--bench-frames", options.benchFrames, "Frames per measurement")->check(CLI::Range(10L, 100000L));
  app.add_option("--bench-json", options.benchJson, "Also write the measurements here as JSON");
  app.add_flag("--validate", options.validation, "Enable the Vulkan validation layer");
  app.add_option("--say,--text", options.say,
                 "Say this (espeak-ng), lip-synced, with sound; with --audio, the recording's transcript; Enter types "
                 "another line");
  app.add_option("--audio", options.audio,
                 "Play this recording (WAV, MP3, Ogg, FLAC, ...) lip-synced on the audio clock: aligned to its "
                 "transcript (--text), else its phonemes recognised (English) or its loudness");
  app.add_option("--voice", options.voice.voice, "espeak-ng voice or language")->capture_default_str();
  app.add_option("--rate", options.voice.rate, "Speaking rate, words per minute")->check(CLI::Range(80, 450));
  app.add_option("--emotion", options.emotion,
                 "An expression while speaking: joy|sadness|anger|fear|disgust|surprise[:0..1]");
  app.add_option("--report-json", options.reportJson,
                 "Write the run's frame count and start-up timings here (benches)");
  app.add_flag("--quit-after-speech", options.quitAfterSpeech, "Quit once the --say line has been spoken (testing)");
  app.add_option("--track", options.track,
                 "Puppeteer the head from a face: a webcam (v4l2:/dev/video0), a generated source (lavfi:...) or a "
                 "video file played at its own rate");
  app.add_option("--track-out", options.trackOut,
                 "With --track: write the tracked FAP stream here when the viewer closes");
  app.add_option("--focal", options.focal, "With --track: the camera's focal length in image heights (default 1.2)")
      ->check(CLI::Range(0.1f, 100.0f));
  app.add_option("--control", options.control,
                 "Let other programs drive the head: JSON lines on stdin, unix:PATH (a socket, mode 0600) or "
                 "tcp:127.0.0.1:PORT (a token first); see docs/control.md");
  app.add_option("--control-token", options.controlToken,
                 "TCP: read the token from this file, or write a new one here (0600); default "
                 "$XDG_RUNTIME_DIR/facestyler-control-PORT.token");
  app.add_flag("--allow-remote", options.allowRemote,
               "TCP: listen on an address other than loopback (the token is still required)");
  facestyler::cli::addVersionFlag(app, "facestyler-viewer");
  app.footer(
      "Examples:\n"
      "  facestyler-viewer --head facestyler-demo/head --environment photo\n"
      "  facestyler-viewer --head me/head --fap talk.fap --speed 0.5");
  if (const auto exit = facestyler::cli::parseOrExit(app, argc, argv)) return *exit;
  try {
    for (const facestyler::TextExtent& e : facestyler::parseExtentList(bench))
      options.bench.push_back({e.width, e.height});
  } catch (const facestyler::Error& e) {
    throw facestyler::Error(e.kind(), std::string("--bench: ") + e.what());
  }
  return facestyler::viewer::run(options);
}

}  // namespace

int main(int argc, char** argv) {
  return facestyler::viewer::program.run([&] { return runMain(argc, argv); });
}
