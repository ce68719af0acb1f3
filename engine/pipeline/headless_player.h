// Plays a FAP stream on the talking head with no window: every frame rendered
// offscreen, optionally read back (PNG frames, tests), or only measured
// (benchmarks: frame time, CPU animation time, GPU time from timestamps).
#pragma once

#include "fap/fap_file.h"
#include "fap/fap_sequencer.h"
#include "fap/high_level.h"
#include "render/talking_head.h"

#include <functional>
#include <vector>

namespace facestyler::gpu {
class Context;
}

namespace facestyler {

struct PlayOptions {
  uint32_t width = 1280, height = 720;
  size_t frames = 0;      // 0 = the whole stream once; more loops it
  bool readBack = false;  // hand every frame's image to `onFrame`, in order, while the next renders
  std::function<void(size_t frame, const Image8& image)> onFrame;
  glm::vec4 background = kSceneBackground;  // where neither the head nor an environment is drawn
};

struct PlayStats {
  std::vector<double> frameMs;     // wall time per frame (pipelined, two frames in flight)
  std::vector<double> cpuMs;       // FAP expansion + upload per frame
  std::vector<double> gpuMs;       // GPU time per frame (timestamps; empty where unsupported)
  std::vector<double> readbackMs;  // per read-back frame: copying it out of the mapped buffer
  std::vector<double> consumerMs;  // per read-back frame: time spent in onFrame
  double totalSeconds = 0.0;
};

PlayStats playHeadless(gpu::Context& ctx, TalkingHead& scene, const FapStream& stream, const PlayOptions& options);
// Frames until `next(f, values)` returns false, each filling frame f's values
// (options.frames unused): a head driven as it plays.
PlayStats playHeadless(gpu::Context& ctx, TalkingHead& scene, const std::function<bool(size_t, FapValues&)>& next,
                       const PlayOptions& options);

}  // namespace facestyler
