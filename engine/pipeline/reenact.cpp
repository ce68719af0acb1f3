#include "pipeline/reenact.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "media/audio_decode.h"
#include "media/video_reader.h"
#include "media/video_writer.h"
#include "pipeline/headless_player.h"
#include "render/talking_head.h"

#include <algorithm>
#include <chrono>
#include <map>

namespace facestyler {

namespace {

// The frames of `source` nearest each track frame's time, read in order.
class SourceFrames {
public:
  SourceFrames(const std::string& source, const TrackResult& track) : reader_(source, readOptions(track)) {}
  const Image8& at(double seconds) {
    while (!ended_ && (!have_ || next_.seconds <= seconds)) {
      if (have_) current_ = std::move(next_);
      have_ = reader_.next(next_);
      if (!have_) ended_ = true;
      if (current_.image.empty() && have_) {
        current_ = next_;
        have_ = false;
      }
    }
    if (have_ && std::abs(next_.seconds - seconds) < std::abs(current_.seconds - seconds)) return next_.image;
    return current_.image;
  }

private:
  static VideoReadOptions readOptions(const TrackResult& track) {
    VideoReadOptions o;
    o.maxSide = std::max(track.source.workWidth, track.source.workHeight);
    return o;
  }
  VideoReader reader_;
  VideoFrame current_, next_;
  bool have_ = false, ended_ = false;
};

int evenDown(int v) { return std::max(2, v & ~1); }

}  // namespace

namespace {

void renderOver(gpu::Context& ctx, TalkingHead& scene, const TrackResult& track, const std::vector<size_t>& picked,
                glm::vec4 background, const std::function<void(size_t frame, const Image8& render)>& onFrame) {
  PlayOptions o;
  o.background = background;
  o.width = uint32_t(track.source.workWidth);
  o.height = uint32_t(track.source.workHeight);
  o.readBack = true;
  o.onFrame = [&](size_t k, const Image8& image) { onFrame(picked[k], image); };
  playHeadless(
      ctx, scene,
      [&](size_t k, FapValues& values) {
        if (k >= picked.size()) return false;
        const size_t f = picked[k];
        values = track.values[f];
        scene.setViewProj(pinholeViewProj(track.camera.focalPx, o.width, o.height, track.translations[f]));
        return true;
      },
      o);
  scene.setViewProj(std::nullopt);
}

std::vector<size_t> everyNth(const TrackResult& track, size_t every) {
  std::vector<size_t> picked;
  for (size_t f = 0; f < track.values.size(); f += std::max<size_t>(every, 1)) picked.push_back(f);
  return picked;
}

}  // namespace

void renderTrackedFrames(gpu::Context& ctx, TalkingHead& scene, const TrackResult& track, size_t every,
                         const std::function<void(size_t frame, const Image8& render)>& onFrame) {
  renderOver(ctx, scene, track, everyNth(track, every), kSceneBackground, onFrame);
}

void renderTrackedMattes(gpu::Context& ctx, TalkingHead& scene, const TrackResult& track, size_t every,
                         const std::function<void(size_t frame, const Image8& render)>& onFrame) {
  const bool environment = scene.options().environment;
  scene.options().environment = false;
  const std::vector<size_t> all = everyNth(track, every);
  constexpr size_t kChunk = 64;  // frames held over black while the same are drawn over white
  for (size_t begin = 0; begin < all.size(); begin += kChunk) {
    const std::vector<size_t> picked(all.begin() + long(begin),
                                     all.begin() + long(std::min(all.size(), begin + kChunk)));
    std::map<size_t, Image8> overBlack;
    renderOver(ctx, scene, track, picked, glm::vec4(0, 0, 0, 1),
               [&](size_t f, const Image8& image) { overBlack[f] = image; });
    renderOver(ctx, scene, track, picked, glm::vec4(1, 1, 1, 1), [&](size_t f, const Image8& white) {
      Image8& out = overBlack.at(f);
      for (size_t i = 0; i < out.pixels.size(); i += 4) {
        // Over black a.c, over white a.c + (1 - a) (in the stored values: near enough for a matte).
        const int shows = (int(white.pixels[i]) - out.pixels[i] + int(white.pixels[i + 1]) - out.pixels[i + 1] +
                           int(white.pixels[i + 2]) - out.pixels[i + 2]) /
                          3;
        const int alpha = std::clamp(255 - shows, 0, 255);
        out.pixels[i + 3] = uint8_t(alpha);
        for (int c = 0; c < 3; ++c)  // the colour over black, un-premultiplied
          out.pixels[i + size_t(c)] = alpha ? uint8_t(std::min(255, out.pixels[i + size_t(c)] * 255 / alpha)) : 0;
      }
      onFrame(f, out);
      overBlack.erase(f);
    });
  }
  scene.options().environment = environment;
}

ReenactTimes writeReenactment(gpu::Context& ctx, TalkingHead& scene, const TrackResult& track,
                              const std::string& source, const std::filesystem::path& output,
                              const ReenactOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  checkVideoName(output);
  const int w = evenDown(track.source.workWidth), h = evenDown(track.source.workHeight);
  ReenactTimes times;
  times.width = options.layout == ReenactLayout::SideBySide ? 2 * w : w;
  times.height = h;
  MonoAudio audio;
  if (track.source.hasAudio && !track.source.live) {
    audio = decodeAudioFile(source, 22050);
    // As long as the frames re-performed (a track of part of the video).
    const auto samples = size_t(std::llround(double(track.values.size()) / track.source.fps * audio.sampleRate));
    if (audio.samples.size() > samples) audio.samples.resize(samples);
    times.soundSeconds = double(audio.samples.size()) / audio.sampleRate;
  }
  VideoSettings settings;
  settings.width = times.width;
  settings.height = times.height;
  settings.fps = std::max(1, int(std::lround(track.source.fps)));
  std::optional<SourceFrames> frames;
  if (options.layout == ReenactLayout::SideBySide) frames.emplace(source, track);
  writeAtomically(output, [&](const std::filesystem::path& tmp) {
    VideoWriter writer(tmp, settings, std::move(audio));
    renderTrackedFrames(ctx, scene, track, 1, [&](size_t f, const Image8& render) {
      Image8 out(times.width, times.height);
      const int x0 = options.layout == ReenactLayout::SideBySide ? w : 0;
      if (frames) {
        const Image8& real = frames->at(double(f) / track.source.fps);
        for (int y = 0; y < h && y < real.height; ++y)
          std::copy_n(real.at(0, y), size_t(std::min(w, real.width)) * 4, out.at(0, y));
      }
      for (int y = 0; y < h; ++y) std::copy_n(render.at(0, y), size_t(w) * 4, out.at(x0, y));
      if (options.onFrame) options.onFrame(f, out);
      writer.addFrame(std::move(out));
      ++times.frames;
      if (options.progress) options.progress(f + 1, track.values.size());
    });
    writer.finish();
  });
  times.totalSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return times;
}

}  // namespace facestyler
