#include "serve/live_server.h"

#include "core/error.h"
#include "live/audio_sink.h"
#include "live/live_head.h"
#include "media/video_writer.h"
#include "pipeline/headless_player.h"
#include "render/talking_head.h"
#include "serve/control_session.h"

#include <chrono>
#include <cmath>
#include <deque>
#include <numbers>
#include <thread>

namespace facestyler::serve {

LiveServerStats serveLive(gpu::Context& ctx, TalkingHead& scene, live::LiveHead& head, ControlSession* control,
                          const LiveServerOptions& options) {
  using Clock = std::chrono::steady_clock;
  VideoSettings settings;
  settings.width = options.width;
  settings.height = options.height;
  settings.fps = options.fps;
  settings.crf = options.crf;
  settings.live = true;
  settings.liveSampleRate = options.sampleRate;
  settings.container = options.container;
  VideoWriter writer(options.output, settings, {});
  PlayOptions play;
  play.width = uint32_t(options.width);
  play.height = uint32_t(options.height);
  play.readBack = true;
  std::deque<std::vector<int16_t>> sound;  // each frame's, until the frame is read back
  play.onFrame = [&](size_t, const Image8& image) {
    writer.addFrame(image, std::move(sound.front()));
    sound.pop_front();
  };
  LiveServerStats stats;
  const double frameSeconds = 1.0 / options.fps;
  const auto start = Clock::now();
  constexpr double kDegrees = 180.0 / std::numbers::pi;
  const auto next = [&](size_t f, FapValues& values) {
    const double seconds = double(f) * frameSeconds;
    if (options.seconds > 0.0 && seconds >= options.seconds) return false;
    if (options.stop && options.stop->load()) return false;
    if (options.realtime) {
      const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
      const auto now = Clock::now();
      if (now < due) std::this_thread::sleep_until(due);
      else if (f > 0) {
        const double late = std::chrono::duration<double>(now - due).count();
        if (late > frameSeconds) ++stats.lateFrames;
        stats.worstLateness = std::max(stats.worstLateness, late);
      }
    }
    if (options.script && !options.script(f, head)) return false;
    if (control && !control->poll(head, scene, seconds)) return false;
    try {
      head.speech().update(options.note);
    } catch (const Error& e) {  // an untagged line that failed (a script's): the server goes on
      if (options.note) options.note(std::string("cannot say that: ") + e.what());
    }
    const OrbitCamera& camera = scene.camera();
    values = head.values(seconds, camera.yaw * kDegrees, camera.pitch * kDegrees);  // the sound at `seconds`
    if (options.overlay) options.overlay(f, values);
    if (options.shown) options.shown(f, values);
    // The sound heard during this frame.
    auto* sink = dynamic_cast<live::ManualSink*>(head.speech().sink());
    if (head.speech().sink() && !sink)
      throw Error(ErrorKind::InvalidInput, "serve: the head's speech must sound through a ManualSink");
    if (sink && sink->sampleRate() != options.sampleRate)
      throw Error(ErrorKind::InvalidInput, "serve: the speech sounds at " + std::to_string(sink->sampleRate()) +
                                               " Hz, the stream at " + std::to_string(options.sampleRate));
    const auto samples = size_t(std::llround(double(f + 1) * options.sampleRate / options.fps) -
                                std::llround(double(f) * options.sampleRate / options.fps));
    sound.push_back(sink ? sink->advanceSamples(samples) : std::vector<int16_t>(samples, 0));
    ++stats.frames;
    return true;
  };
  playHeadless(ctx, scene, next, play);
  writer.finish();
  stats.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return stats;
}

}  // namespace facestyler::serve
