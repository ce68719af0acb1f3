// The baked head speaking in the editor's 3D pane, on request: the engine's
// talking head (skin, eyes, hair, mouth interior, animated by the rig) playing
// a FAP file or the built-in talking stream in a loop on its own clock.
#pragma once

#include "fap/fap_file.h"
#include "pipeline/fap_clock.h"
#include "pipeline/head_builder.h"
#include "pipeline/headless_player.h"
#include "render/offscreen_target.h"
#include "render/talking_head.h"

#include <memory>

namespace facestyler::editor {

class HeadPlayer {
public:
  HeadPlayer(gpu::Context& ctx, const HeadBuild& build, FapStream stream, uint32_t framesInFlight);
  void advance(double seconds) { clock_.advance(seconds); }
  size_t frame() const { return clock_.frame(); }
  size_t frames() const { return stream_.frames.size(); }
  // Outside a pass: this frame (slot `slot`) into `target`, left ready to sample.
  void record(VkCommandBuffer cmd, uint32_t slot, OffscreenTarget& target, const OrbitCamera& camera,
              const glm::vec4& clear);

private:
  FapStream stream_;
  FapSequencer sequencer_;
  FapClock clock_;
  std::unique_ptr<TalkingHead> scene_;
};

}  // namespace facestyler::editor
