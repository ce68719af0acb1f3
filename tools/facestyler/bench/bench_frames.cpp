#include "animation/animation_rig.h"
#include "bench.h"
#include "commands.h"
#include "core/error.h"
#include "fap/fap_file.h"
#include "fap/synthetic_stream.h"
#include "gpu/context.h"
#include "pipeline/head_builder.h"
#include "pipeline/playable_head.h"
#include "core/statistics.h"
#include "pipeline/headless_player.h"

#include <algorithm>
#include <cmath>

namespace facestyler::bench {

std::string FrameMode::name() const {
  return std::string(textured ? "textured" : "smooth") + (textured ? (cached ? "/cached" : "/standard") : "") +
         (fullScene ? "/full" : "/face");
}

std::vector<FrameCell> runFrameBench(gpu::Context& ctx, const Settings& s,
                                     const std::function<void(const FrameCell&)>& done) {
  const PlayableHead loaded = loadPlayableHead(*s.generic, s.head);
  const HeadBuild& build = loaded.build;
  const AnimationRig& rig = loaded.rig;
  // By default a built-in talking stream as long as the thesis's FAP file.
  const FapStream stream = s.fap.empty() ? syntheticTalkStream() : readFap(s.fap);
  for (const std::string& n : stream.notes) cli::printNote(n);
  std::vector<FrameCell> cells;
  for (const Resolution& r : s.resolutions) {
    TalkingHead scene(ctx, build.assets, rig, VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_D32_SFLOAT, 2);
    if (!s.environment.empty()) scene.environment().load(s.environment);
    for (const FrameMode& m : s.modes) {
      scene.options().textured = m.textured;
      scene.options().textures = m.cached ? TextureMode::Cached : TextureMode::Standard;
      scene.options().environment = m.fullScene;
      scene.options().hair = m.fullScene;
      PlayOptions options;
      options.width = r.width;
      options.height = r.height;
      options.frames = std::min<size_t>(8, s.frames);  // warm-up: pipelines, caches, the environment blur
      playHeadless(ctx, scene, stream, options);
      options.frames = s.frames;
      const PlayStats stats = playHeadless(ctx, scene, stream, options);
      FrameCell c;
      c.resolution = r;
      c.mode = m;
      c.frames = stats.frameMs.size();
      c.medianMs = percentile(stats.frameMs, 0.5);
      c.p10Ms = percentile(stats.frameMs, 0.1);
      c.p90Ms = percentile(stats.frameMs, 0.9);
      c.cpuMs = percentile(stats.cpuMs, 0.5);
      c.gpuMs = stats.gpuMs.empty() ? -1.0 : percentile(stats.gpuMs, 0.5);
      cells.push_back(c);
      if (done) done(c);
    }
  }
  return cells;
}

}  // namespace facestyler::bench
