#include "pipeline/headless_player.h"

#include "core/error.h"
#include "gpu/context.h"
#include "gpu/frame_ring.h"
#include "gpu/query_pool.h"
#include "gpu/readback.h"
#include "render/offscreen_target.h"

#include <algorithm>
#include <chrono>

namespace facestyler {

PlayStats playHeadless(gpu::Context& ctx, TalkingHead& scene, const FapStream& stream, const PlayOptions& options) {
  const size_t frames = options.frames ? options.frames : stream.frames.size();
  FapSequencer sequencer(stream);
  return playHeadless(
      ctx, scene,
      [&](size_t f, FapValues& values) {
        if (f >= frames) return false;
        values = sequencer.values(f);
        return true;
      },
      options);
}

PlayStats playHeadless(gpu::Context& ctx, TalkingHead& scene, const std::function<bool(size_t, FapValues&)>& next,
                       const PlayOptions& options) {
  using Clock = std::chrono::steady_clock;
  OffscreenTarget target(ctx, options.width, options.height);
  constexpr uint32_t kInFlight = 2;
  gpu::FrameRing ring(ctx.device(), kInFlight);
  std::vector<gpu::TimestampPool> timers;
  for (uint32_t i = 0; i < kInFlight; ++i) timers.emplace_back(ctx.device(), 2);
  std::vector<bool> timed(kInFlight, false);
  // One read-back buffer per slot: frame f is copied out when its slot comes round again
  // (or at the end), so the GPU renders frame f+1 meanwhile.
  std::vector<gpu::Buffer> readback(options.readBack ? kInFlight : 0);
  for (gpu::Buffer& b : readback) b = gpu::createReadbackBuffer(ctx.device(), target.color());
  std::vector<long long> pending(kInFlight, -1);
  PlayStats stats;
  FapValues values{};
  const auto ms = [](Clock::time_point from, Clock::time_point to) {
    return std::chrono::duration<double, std::milli>(to - from).count();
  };
  const auto deliver = [&](uint32_t slot) {
    if (pending[slot] < 0) return;
    const auto copyStart = Clock::now();
    Image8 image = gpu::unpackImage8(readback[slot], target.color());
    const auto copied = Clock::now();
    stats.readbackMs.push_back(ms(copyStart, copied));
    if (options.onFrame) options.onFrame(size_t(pending[slot]), image);
    stats.consumerMs.push_back(ms(copied, Clock::now()));
    pending[slot] = -1;
  };
  const auto start = Clock::now();
  auto last = start;
  for (size_t f = 0;; ++f) {
    const auto cpuStart = Clock::now();
    if (!next(f, values)) break;
    VkCommandBuffer cmd = ring.begin();
    const uint32_t slot = ring.slot();
    if (timed[slot]) {
      if (auto t = timers[slot].elapsedMs(0, 1)) stats.gpuMs.push_back(*t);
    }
    if (options.readBack) deliver(slot);
    scene.head().update(slot, values);
    stats.cpuMs.push_back(ms(cpuStart, Clock::now()));
    timers[slot].reset(cmd);
    timers[slot].write(cmd, 0, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
    scene.begin(cmd, target.extent(), target.colorAttachment(), target.depthAttachment(), options.background);
    scene.draw(cmd, slot, target.extent());
    target.end(cmd);
    if (options.readBack) {
      gpu::recordReadback(cmd, target.color(), target.colorState(), readback[slot]);
      pending[slot] = static_cast<long long>(f);
    }
    timers[slot].write(cmd, 1, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT);
    timed[slot] = timers[slot].supported();
    ring.submit();
    const auto now = Clock::now();
    stats.frameMs.push_back(ms(last, now));
    last = now;
  }
  ring.waitAll();
  if (options.readBack) {  // the last frames, oldest first
    std::vector<uint32_t> slots;
    for (uint32_t s = 0; s < kInFlight; ++s)
      if (pending[s] >= 0) slots.push_back(s);
    std::sort(slots.begin(), slots.end(), [&](uint32_t a, uint32_t b) { return pending[a] < pending[b]; });
    for (uint32_t s : slots) deliver(s);
  }
  for (uint32_t s = 0; s < kInFlight; ++s)
    if (timed[s])
      if (auto t = timers[s].elapsedMs(0, 1)) stats.gpuMs.push_back(*t);
  stats.totalSeconds = std::chrono::duration<double>(Clock::now() - start).count();
  return stats;
}

}  // namespace facestyler
