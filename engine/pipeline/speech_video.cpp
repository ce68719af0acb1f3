#include "pipeline/speech_video.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "pipeline/headless_player.h"

#include <chrono>
#include <cmath>
#include <numeric>

namespace facestyler {

SpeechVideoTimes writeSpeechVideo(gpu::Context& ctx, TalkingHead& scene, const FapStream& stream, MonoAudio audio,
                                  const std::filesystem::path& output, const SpeechVideoOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (stream.frames.empty()) throwFileError(ErrorKind::InvalidInput, output.string(), "the FAP stream has no frames");
  const double fps = std::round(stream.fps);
  if (std::abs(stream.fps - fps) > 1e-6 || fps < 1.0 || fps > 240.0)
    throwFileError(ErrorKind::InvalidInput, output.string(),
                   "a video needs a whole frame rate in 1..240; the stream's is " + std::to_string(stream.fps));
  checkVideoName(output);
  SpeechVideoTimes times;
  writeAtomically(output, [&](const std::filesystem::path& tmp) {
    VideoSettings settings;
    settings.width = options.width;
    settings.height = options.height;
    settings.fps = int(fps);
    settings.crf = options.crf;
    VideoWriter writer(tmp, settings, std::move(audio));
    PlayOptions play;
    play.width = uint32_t(options.width);
    play.height = uint32_t(options.height);
    play.frames = stream.frames.size();
    play.readBack = true;
    play.onFrame = [&](size_t f, const Image8& image) {
      writer.addFrame(image);
      if (options.progress) options.progress(double(f + 1) / double(stream.frames.size()));
    };
    const PlayStats stats = playHeadless(ctx, scene, stream, play);
    writer.finish();
    times.frames = stats.frameMs.size();
    const double readbackMs = std::accumulate(stats.readbackMs.begin(), stats.readbackMs.end(), 0.0);
    const double handingMs = std::accumulate(stats.consumerMs.begin(), stats.consumerMs.end(), 0.0);  // to the encoder
    times.readbackSeconds = readbackMs / 1000.0;
    times.renderSeconds = stats.totalSeconds - (readbackMs + handingMs) / 1000.0;
    times.encodeSeconds = writer.times().encodeSeconds;
  });
  times.totalSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return times;
}

}  // namespace facestyler
