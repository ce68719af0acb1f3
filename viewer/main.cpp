// facestyler-viewer: the talking head in a window. GLFW + Vulkan swapchain;
// the engine records the scene (blurred environment, animated head, hair,
// eyes) into each swapchain image.
//
// Keys: space pause, left/right single step, +/- speed, L loop, T textured,
// E environment, B / shift-B blur, S screenshot, R reset camera, Enter type a
// line for the head to say (Enter speaks it, Esc cancels), Esc quit.
// Mouse: drag to orbit, wheel to zoom.
#include "animation/animation_rig.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "fap/fap_file.h"
#include "fap/synthetic_stream.h"
#include "gpu/context.h"
#include "gpu/frame_ring.h"
#include "gpu/gpu_image.h"
#include "gpu/readback.h"
#include "image/image_io.h"
#include "pipeline/fap_clock.h"
#include "pipeline/head_builder.h"
#include "pipeline/headless_player.h"
#include "pipeline/playable_head.h"
#include "gpu/render_pass.h"
#include "render/talking_head.h"
#include "fps_overlay.h"
#include "speech_session.h"
#include "surface.h"
#include "swapchain.h"
#include "window.h"
#include "window_bench.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <cstdio>
#include <memory>
#include <string>

namespace facestyler::viewer {
namespace {

struct Options {
  int width = 1280;
  int height = 720;
  long frames = 0;      // 0 = run until closed
  int resizeEvery = 0;  // frames between synthetic resizes (tests)
  long screenshotFrame = -1;  // take a screenshot at this frame (tests), as the S key does
  std::vector<VkExtent2D> bench;  // --bench: measure these window sizes, then quit
  long benchFrames = 300;
  std::string benchJson;
  std::string head = "facestyler-demo/head";
  std::string fap;
  std::string environment;
  float blur = 8.0f;
  float speed = 1.0f;
  std::string device;
  bool validation = false;
  std::string say;  // --say: speak this at start
  SpeechOptions voice;
  std::string emotion;
  bool quitAfterSpeech = false;
  std::string reportJson;  // --report-json: the run's timings (benches)
};

struct Input {
  bool dragging = false;
  double lastX = 0, lastY = 0;
  double scroll = 0;
  bool screenshot = false;
  bool typing = false;  // Enter: the keys type a line to say
  std::string typed;
};

// When main began (the first frame's time is measured from it).
const auto startedAt = std::chrono::steady_clock::now();

int run(const Options& options) {
  double firstFrame = 0.0;
  if (!std::filesystem::exists(std::filesystem::path(options.head) / "face.fdp"))
    throw Error(ErrorKind::Io, options.head + ": no baked head here (face.fdp missing); make one with "
                               "`build/tools/facestyler demo` or `facestyler bake`, or pass --head");
  // Without a FAP file: the built-in talking stream (visemes, expressions, blinks, head motion).
  const FapStream stream = options.fap.empty() ? syntheticTalkStream(952) : readFap(options.fap);
  const auto note = [](const std::string& n) { std::fprintf(stderr, "facestyler-viewer: note: %s\n", n.c_str()); };
  std::future<PlayableHead> loading = loadPlayableHeadAsync(options.head, note);  // while the window and Vulkan start

  Window window(options.width, options.height, "Face Styler");
  // The viewer owns the instance and the window's surface; the context borrows them.
  gpu::Instance instance(gpu::instanceOptionsFromEnvironment({options.validation, false, Window::requiredInstanceExtensions()}));
  const Surface surface(instance.get(), window);
  gpu::ContextOptions ctxOptions;
  ctxOptions.device = options.device;
  ctxOptions.deviceExtensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
  ctxOptions.presentTo = surface.get();
  ctxOptions.note = note;
  gpu::Context ctx(instance, ctxOptions);
  ctx.validationLog().setEcho(true);

  auto swapchain = std::make_unique<Swapchain>(ctx, surface.get(), window.framebufferSize());
  constexpr uint32_t kInFlight = 2;
  gpu::FrameRing frames(ctx.device(), kInFlight);
  std::vector<gpu::Semaphore> imageAvailable;
  for (uint32_t i = 0; i < kInFlight; ++i) imageAvailable.push_back(gpu::createSemaphore(ctx.vkDevice()));
  auto makeDepth = [&] {
    return gpu::GpuImage(ctx.device(), {swapchain->extent().width, swapchain->extent().height, VK_FORMAT_D32_SFLOAT,
                                        VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT});
  };
  gpu::GpuImage depth = makeDepth();

  const PlayableHead loaded = loading.get();
  TalkingHead scene(ctx, loaded.build.assets, loaded.rig, swapchain->format(), VK_FORMAT_D32_SFLOAT, kInFlight);
  if (!options.environment.empty()) scene.environment().load(options.environment);
  scene.environment().setBlurRadius(options.blur);
  FpsOverlay overlay(ctx, swapchain->format(), VK_FORMAT_D32_SFLOAT);
  FapClock clock(stream.fps, stream.frames.size());
  clock.setSpeed(options.speed);
  FapSequencer sequencer(stream);
  SpeechAnimationOptions speechAnimation;
  if (!options.emotion.empty()) speechAnimation.emotion = parseEmotion(options.emotion);
  SpeechSession speech(options.voice, speechAnimation);
  bool speechMode = !options.say.empty();
  if (speechMode) speech.say(options.say);  // synthesised while the window and Vulkan start
  const FapStream* speechStream = nullptr;
  std::optional<FapSequencer> speechSequencer;
  double firstAudio = -1.0, firstAudioAfterFrame = -1.0;
  size_t lineFrames = 0, lastLineFrame = 0;  // the last line's length and the furthest frame of it shown

  Input input;
  glfwSetWindowUserPointer(window.handle(), &input);
  glfwSetScrollCallback(window.handle(), [](GLFWwindow* w, double, double dy) {
    static_cast<Input*>(glfwGetWindowUserPointer(w))->scroll += dy;
  });
  glfwSetCharCallback(window.handle(), [](GLFWwindow* w, unsigned int codepoint) {
    auto* in = static_cast<Input*>(glfwGetWindowUserPointer(w));
    if (!in->typing || in->typed.size() > 2000) return;
    // UTF-8
    if (codepoint < 0x80) in->typed += char(codepoint);
    else if (codepoint < 0x800) in->typed += {char(0xC0 | (codepoint >> 6)), char(0x80 | (codepoint & 0x3F))};
    else if (codepoint < 0x10000)
      in->typed += {char(0xE0 | (codepoint >> 12)), char(0x80 | ((codepoint >> 6) & 0x3F)), char(0x80 | (codepoint & 0x3F))};
    else
      in->typed += {char(0xF0 | (codepoint >> 18)), char(0x80 | ((codepoint >> 12) & 0x3F)),
                    char(0x80 | ((codepoint >> 6) & 0x3F)), char(0x80 | (codepoint & 0x3F))};
  });
  bool keyDown[GLFW_KEY_LAST + 1] = {};
  auto pressed = [&](int key) {
    const bool down = glfwGetKey(window.handle(), key) == GLFW_PRESS;
    const bool edge = down && !keyDown[key];
    keyDown[key] = down;
    return edge;
  };
  VkExtent2D lastSize = window.framebufferSize();

  auto recreate = [&] {
    frames.waitAll();
    window.waitWhileMinimized();
    swapchain->recreate(window.framebufferSize());
    depth = makeDepth();
    lastSize = window.framebufferSize();
  };

  const glm::vec4 background(0.16f, 0.18f, 0.22f, 1.0f);
  // Records the frame's rendering into the acquired image: the scene, or (the
  // present-only ceiling of the bench) just a clear. Ends outside the pass.
  auto recordFrame = [&](VkCommandBuffer cmd, uint32_t slot, uint32_t image, bool withScene, gpu::ImageState& colorState) {
    const VkExtent2D extent = swapchain->extent();
    const Attachment color{swapchain->image(image), swapchain->view(image), &colorState};
    if (withScene) {
      gpu::ImageState depthState = gpu::state::Undefined;
      overlay.recordUpload(cmd);
      scene.begin(cmd, extent, color, {depth.get(), depth.view(), &depthState}, background);
      scene.draw(cmd, slot, extent);
      overlay.draw(cmd, extent);
    } else {
      beginPass(cmd, extent, color, {}, background);
    }
    vkCmdEndRendering(cmd);
  };
  if (!options.bench.empty()) {
    WindowBenchHooks hooks{recreate, recordFrame,
                           [&](uint32_t slot, size_t f) { scene.head().update(slot, sequencer.values(f % stream.frames.size())); }};
    const auto rows = runWindowBench(window, *swapchain, frames, imageAvailable, options.bench, options.benchFrames, hooks);
    const VkPresentModeKHR mode = swapchain->presentMode();
    const std::string modeName = mode == VK_PRESENT_MODE_IMMEDIATE_KHR ? "immediate"
                                 : mode == VK_PRESENT_MODE_MAILBOX_KHR ? "mailbox"
                                                                       : "fifo";
    if (!options.benchJson.empty())
      writeFileAtomically(options.benchJson, windowBenchJson(rows, ctx.device().info().properties.deviceName, modeName,
                                                             swapchain->imageCount(), options.benchFrames));
    frames.waitAll();
    ctx.device().waitIdle();
    return ctx.validationLog().exitCode();  // (each message was echoed as it came)
  }

  const auto start = std::chrono::steady_clock::now();
  auto lastTick = start, lastTitle = start;
  long frame = 0, framesSinceTitle = 0;
  while (!window.shouldClose() && (options.frames == 0 || frame < options.frames)) {
    window.poll();
    if (options.resizeEvery && frame % options.resizeEvery == options.resizeEvery - 1)
      window.requestSize(frame / options.resizeEvery % 2 ? options.width : options.width / 2 + 37,
                         frame / options.resizeEvery % 2 ? options.height : options.height / 2 + 11);
    const VkExtent2D size = window.framebufferSize();
    if (size.width != lastSize.width || size.height != lastSize.height) recreate();

    // Input.
    if (input.typing) {  // a line to say: only Enter, Backspace and Esc act
      if (pressed(GLFW_KEY_ENTER) || pressed(GLFW_KEY_KP_ENTER)) {
        input.typing = false;
        if (input.typed.find_first_not_of(" \t") != std::string::npos) {
          speech.say(input.typed);
          speechMode = true;
        }
      } else if (pressed(GLFW_KEY_ESCAPE)) {
        input.typing = false;
      } else if (pressed(GLFW_KEY_BACKSPACE) && !input.typed.empty()) {
        while (!input.typed.empty() && (static_cast<unsigned char>(input.typed.back()) & 0xC0) == 0x80)
          input.typed.pop_back();  // one code point: its continuation bytes, then its first byte
        if (!input.typed.empty()) input.typed.pop_back();
      }
      const std::string title = "Face Styler - say: " + input.typed + "_  (Enter speaks, Esc cancels)";
      glfwSetWindowTitle(window.handle(), title.c_str());
    } else {
      if (pressed(GLFW_KEY_ENTER) || pressed(GLFW_KEY_KP_ENTER)) {
        input.typing = true;
        input.typed.clear();
      }
      if (pressed(GLFW_KEY_ESCAPE)) break;
      if (pressed(GLFW_KEY_SPACE)) clock.setPaused(!clock.paused());
      if (pressed(GLFW_KEY_RIGHT)) clock.step(1);
      if (pressed(GLFW_KEY_LEFT)) clock.step(-1);
      if (pressed(GLFW_KEY_EQUAL) || pressed(GLFW_KEY_KP_ADD)) clock.setSpeed(clock.speed() * 1.25);
      if (pressed(GLFW_KEY_MINUS) || pressed(GLFW_KEY_KP_SUBTRACT)) clock.setSpeed(clock.speed() / 1.25);
      if (pressed(GLFW_KEY_L)) clock.setLoop(!clock.loop());  // off: stops on the last frame
      if (pressed(GLFW_KEY_T)) scene.options().textured = !scene.options().textured;
      if (pressed(GLFW_KEY_E)) scene.options().environment = !scene.options().environment;
      if (pressed(GLFW_KEY_B)) {
        const bool shift = glfwGetKey(window.handle(), GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS;
        scene.environment().setBlurRadius(scene.environment().blurRadius() + (shift ? -2.0f : 2.0f));
      }
      if (pressed(GLFW_KEY_R)) scene.camera() = OrbitCamera{};
      if (pressed(GLFW_KEY_S)) input.screenshot = true;
    }
    if (frame == options.screenshotFrame) input.screenshot = true;
    double mx = 0, my = 0;
    glfwGetCursorPos(window.handle(), &mx, &my);
    if (glfwGetMouseButton(window.handle(), GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) {
      if (input.dragging) {
        scene.camera().yaw -= float(mx - input.lastX) * 0.01f;
        scene.camera().pitch = std::clamp(scene.camera().pitch + float(my - input.lastY) * 0.01f, -1.2f, 1.2f);
      }
      input.dragging = true;
    } else {
      input.dragging = false;
    }
    input.lastX = mx;
    input.lastY = my;
    if (input.scroll != 0.0) {
      scene.camera().zoom = std::clamp(scene.camera().zoom * float(std::pow(1.1, input.scroll)), 0.3f, 5.0f);
      input.scroll = 0.0;
    }

    const auto now = std::chrono::steady_clock::now();
    clock.advance(std::chrono::duration<double>(now - lastTick).count());
    lastTick = now;

    VkCommandBuffer cmd = frames.begin();
    const uint32_t slot = frames.slot();
    const VkSemaphore available = imageAvailable[slot].get();
    const std::optional<uint32_t> image = swapchain->acquire(available);
    if (!image) {
      gpu::end(cmd);
      recreate();
      continue;
    }
    if (speechMode) {  // the frame of the sample being heard
      const FapStream& line = speech.stream();
      if (&line != speechStream) speechSequencer.emplace(line), speechStream = &line;
      const size_t shown = speech.frame(std::chrono::duration<double>(lastTick - start).count());
      if (speech.speaking()) lineFrames = line.frames.size(), lastLineFrame = std::max(lastLineFrame, shown);
      scene.head().update(slot, speechSequencer->values(shown));
    } else {
      scene.head().update(slot, sequencer.values(clock.frame()));
    }
    const VkExtent2D extent = swapchain->extent();
    gpu::ImageState colorState = gpu::state::Undefined;
    recordFrame(cmd, slot, *image, true, colorState);
    // A screenshot through the one readback path (gpu/readback.h).
    const gpu::ReadbackImage presented(swapchain->image(*image), VK_IMAGE_ASPECT_COLOR_BIT, extent.width, extent.height,
                                       swapchain->format());
    std::optional<gpu::Buffer> shot;
    if (input.screenshot) {
      shot = gpu::createReadbackBuffer(ctx.device(), presented);
      gpu::recordReadback(cmd, presented, colorState, *shot);
    }
    gpu::imageBarrier(cmd, swapchain->image(*image), VK_IMAGE_ASPECT_COLOR_BIT, colorState, gpu::state::Present);
    frames.submit(available, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, swapchain->renderFinished(*image));
    if (shot) {
      frames.waitAll();
      const Image8 pixels = gpu::unpackImage8(*shot, presented);
      const std::string name = "facestyler_screenshot_" + std::to_string(frame) + ".png";
      saveImage(name, pixels);
      std::printf("screenshot: %s\n", name.c_str());
      input.screenshot = false;
    }
    if (!swapchain->present(*image)) recreate();
    if (frame == 0) firstFrame = std::chrono::duration<double>(std::chrono::steady_clock::now() - startedAt).count();
    // A line's sound starts once the head is on screen and the line is ready.
    try {
      if (speech.startIfReady(note) && firstAudio < 0.0) {
        firstAudio = std::chrono::duration<double>(std::chrono::steady_clock::now() - startedAt).count();
        firstAudioAfterFrame = firstAudio - firstFrame;
      }
    } catch (const Error& e) {
      if (!speech.linesSpoken() && !options.say.empty()) throw;  // --say itself is wrong: say so and quit
      note(std::string("cannot say that: ") + e.what());           // a typed line: the viewer goes on
    }
    if (options.quitAfterSpeech && speech.linesSpoken() && !speech.pending() && !speech.speaking()) break;
    ++frame;
    ++framesSinceTitle;
    if (now - lastTitle > std::chrono::milliseconds(500)) {
      const double fps = double(framesSinceTitle) / std::chrono::duration<double>(now - lastTitle).count();
      char title[160];
      if (speechMode)
        std::snprintf(title, sizeof title, "Face Styler - %.0f fps - %s", fps,
                      speech.pending() ? "thinking..." : speech.speaking() ? "speaking" : "listening (Enter to type a line)");
      else
        std::snprintf(title, sizeof title, "Face Styler - %.0f fps - frame %zu/%zu%s - speed %.2fx", fps, clock.frame(),
                      stream.frames.size(), clock.paused() ? " (paused)" : "", clock.speed());
      if (!input.typing) glfwSetWindowTitle(window.handle(), title);
      overlay.setFps(fps);
      lastTitle = now;
      framesSinceTitle = 0;
    }
  }
  frames.waitAll();
  ctx.device().waitIdle();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%ld frames in %.2f s (%.1f fps) on %s; environment blurred %llu time(s); first frame presented %.3f s after "
              "start\n",
              frame, seconds, double(frame) / seconds, ctx.device().info().properties.deviceName,
              static_cast<unsigned long long>(scene.environment().preparedCount()), firstFrame);
  if (speech.linesSpoken())
    std::printf("spoke %zu line(s) through %s; first audio %.3f s after start, %.3f s after the first frame; "
                "last line: frames up to %zu of %zu shown on its audio clock\n",
                speech.linesSpoken(),
                speech.audio() && speech.audio()->available() ? speech.audio()->driver().c_str() : "no device (silently)",
                firstAudio, firstAudioAfterFrame, lastLineFrame, lineFrames);
  if (!options.reportJson.empty()) {
    nlohmann::json report = {{"device", ctx.device().info().properties.deviceName},
                             {"frames", frame},
                             {"seconds", seconds},
                             {"first_frame_s", firstFrame},
                             {"lines_spoken", speech.linesSpoken()}};
    if (speech.linesSpoken()) {
      report["audio_driver"] = speech.audio() && speech.audio()->available() ? speech.audio()->driver() : "none";
      report["first_audio_s"] = firstAudio;
      report["first_audio_after_first_frame_s"] = firstAudioAfterFrame;
    }
    writeFileAtomically(options.reportJson, report.dump(2) + "\n");
  }
  return ctx.validationLog().exitCode();  // (each message was echoed as it came)
}

}  // namespace
}  // namespace facestyler::viewer

int main(int argc, char** argv) {
  facestyler::viewer::Options options;
  CLI::App app{"Face Styler viewer: plays MPEG-4 FAP animation on a baked head"};
  app.add_option("--head", options.head, "Baked head directory (facestyler bake / demo)")->capture_default_str();
  app.add_option("--fap", options.fap, "MPEG-4 FAP file to play, looped (default: a built-in talking stream)");
  app.add_option("--environment", options.environment, "Background image (any format OpenImageIO reads)");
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
  app.add_option("--say", options.say, "Say this (espeak-ng), lip-synced, with sound; Enter types another line");
  app.add_option("--voice", options.voice.voice, "espeak-ng voice or language")->capture_default_str();
  app.add_option("--rate", options.voice.rate, "Speaking rate, words per minute")->check(CLI::Range(80, 450));
  app.add_option("--emotion", options.emotion, "An expression while speaking: joy|sadness|anger|fear|disgust|surprise[:0..1]");
  app.add_option("--report-json", options.reportJson, "Write the run's frame count and start-up timings here (benches)");
  app.add_flag("--quit-after-speech", options.quitAfterSpeech, "Quit once the --say line has been spoken (testing)");
  CLI11_PARSE(app, argc, argv);
  try {
    // WxH,WxH,...
    for (size_t at = 0; !bench.empty() && at <= bench.size();) {
      const size_t end = std::min(bench.find(',', at), bench.size());
      const std::string cell = bench.substr(at, end - at);
      unsigned w = 0, h = 0;
      char extra = 0;
      if (std::sscanf(cell.c_str(), "%ux%u%c", &w, &h, &extra) != 2 || w < 64 || h < 64 || w > 16384 || h > 16384)
        throw facestyler::Error(facestyler::ErrorKind::InvalidInput,
                                "--bench: '" + cell + "' is not a window size WIDTHxHEIGHT (64 to 16384 each)");
      options.bench.push_back({w, h});
      at = end + 1;
    }
    return facestyler::viewer::run(options);
  } catch (const facestyler::Error& e) {
    std::fprintf(stderr, "facestyler-viewer: %s\n", e.what());
    return 1;
  }
}
