// A baked head re-performing a tracked video (track/video_track.h): each
// frame of the track drawn through the video's own camera (its focal length,
// the head's turn from FAPs 48-50 and its place from the sidecar), encoded
// with the video's own sound; side by side with the source frame, or over it
// (ours composited on the real background, for measuring against the video).
#pragma once

#include "image/image.h"
#include "track/video_track.h"

#include <filesystem>
#include <functional>

namespace facestyler::gpu {
class Context;
}

namespace facestyler {

class TalkingHead;

enum class ReenactLayout {
  Head,        // the head alone, over the scene's background
  SideBySide,  // the source frame | the head
};

struct ReenactOptions {
  ReenactLayout layout = ReenactLayout::Head;
  std::function<void(size_t frame, size_t frames)> progress;
  std::function<void(size_t frame, const Image8& image)> onFrame;  // each output frame, as encoded
};

struct ReenactTimes {
  size_t frames = 0;
  int width = 0, height = 0;  // the output's
  double soundSeconds = 0.0;  // of the source's sound, written with it
  double totalSeconds = 0.0;
};

// Writes `output` (MP4/MKV/MOV by name) atomically. `source` is the video the
// track was made from (read again for its frames and sound).
ReenactTimes writeReenactment(gpu::Context& ctx, TalkingHead& scene, const TrackResult& track,
                              const std::string& source, const std::filesystem::path& output,
                              const ReenactOptions& options = {});

// Each track frame of the head drawn at the track's pose over the scene's
// background, as images the size of the track's frames: the callback gets the
// frame's number and the render. `every` picks every Nth frame.
void renderTrackedFrames(gpu::Context& ctx, TalkingHead& scene, const TrackResult& track, size_t every,
                         const std::function<void(size_t frame, const Image8& render)>& onFrame);
// The same, each render with its coverage in alpha (0 where nothing of the
// head is drawn, 255 where it is opaque, between at its antialiased edge):
// drawn over black and over white without the environment, the difference is
// what shows through.
void renderTrackedMattes(gpu::Context& ctx, TalkingHead& scene, const TrackResult& track, size_t every,
                         const std::function<void(size_t frame, const Image8& render)>& onFrame);

}  // namespace facestyler
