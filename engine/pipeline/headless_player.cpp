#include "pipeline/headless_player.h"

#include "core/error.h"
#include "gpu/context.h"
#include "gpu/frame_ring.h"
#include "gpu/query_pool.h"
#include "gpu/readback.h"
#include "render/offscreen_target.h"

#include <chrono>

namespace facestyler {

const FapValues& FapSequencer::values(size_t index) {
  if (stream_.frames.empty()) return current_;
  index %= stream_.frames.size();
  if (index == currentIndex_) return current_;
  if (index < next_) {  // looped or stepped back: replay from the start (unmasked FAPs carry state)
    state_ = {};
    next_ = 0;
  }
  while (next_ <= index) current_ = expandFrame(stream_.frames[next_++], state_);
  currentIndex_ = index;
  return current_;
}

PlayStats playHeadless(gpu::Context& ctx, TalkingHead& scene, const FapStream& stream, const PlayOptions& options) {
  using Clock = std::chrono::steady_clock;
  const size_t frames = options.frames ? options.frames : stream.frames.size();
  OffscreenTarget target(ctx, options.width, options.height);
  constexpr uint32_t kInFlight = 2;
  gpu::FrameRing ring(ctx.device(), kInFlight);
  std::vector<gpu::TimestampPool> timers;
  for (uint32_t i = 0; i < kInFlight; ++i) timers.emplace_back(ctx.device(), 2);
  std::vector<bool> timed(kInFlight, false);
  gpu::Buffer readback;
  if (options.readBack) readback = gpu::createReadbackBuffer(ctx.device(), target.color());
  FapSequencer sequencer(stream);
  PlayStats stats;
  stats.frameMs.reserve(frames);
  stats.cpuMs.reserve(frames);
  const auto start = Clock::now();
  auto last = start;
  for (size_t f = 0; f < frames; ++f) {
    VkCommandBuffer cmd = ring.begin();
    const uint32_t slot = ring.slot();
    if (timed[slot]) {
      if (auto ms = timers[slot].elapsedMs(0, 1)) stats.gpuMs.push_back(*ms);
    }
    const auto cpuStart = Clock::now();
    scene.head().update(slot, sequencer.values(f));
    stats.cpuMs.push_back(std::chrono::duration<double, std::milli>(Clock::now() - cpuStart).count());
    timers[slot].reset(cmd);
    timers[slot].write(cmd, 0, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
    scene.begin(cmd, target.extent(), target.colorAttachment(), target.depthAttachment(),
                glm::vec4(0.16f, 0.18f, 0.22f, 1.0f));
    scene.draw(cmd, slot, target.extent());
    target.end(cmd);
    if (options.readBack) gpu::recordReadback(cmd, target.color(), target.colorState(), readback);
    timers[slot].write(cmd, 1, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT);
    timed[slot] = timers[slot].supported();
    ring.submit();
    if (options.readBack) {
      ring.waitAll();
      if (options.onFrame) options.onFrame(f, gpu::unpackImage8(readback, target.color()));
    }
    const auto now = Clock::now();
    stats.frameMs.push_back(std::chrono::duration<double, std::milli>(now - last).count());
    last = now;
  }
  ring.waitAll();
  for (uint32_t s = 0; s < kInFlight; ++s)
    if (timed[s])
      if (auto ms = timers[s].elapsedMs(0, 1)) stats.gpuMs.push_back(*ms);
  stats.totalSeconds = std::chrono::duration<double>(Clock::now() - start).count();
  return stats;
}

}  // namespace facestyler
