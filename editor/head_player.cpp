#include "head_player.h"

#include "animation/animation_rig.h"

namespace facestyler::editor {

HeadPlayer::HeadPlayer(gpu::Context& ctx, const HeadBuild& build, FapStream stream, uint32_t framesInFlight)
    : stream_(std::move(stream)), sequencer_(stream_), clock_(stream_.fps, stream_.frames.size()) {
  const AnimationRig rig = buildAnimationRig(build.shape.head, build.assets.mouthInterior);
  scene_ = std::make_unique<TalkingHead>(ctx, build.assets, rig, VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_D32_SFLOAT,
                                         framesInFlight);
  scene_->options().environment = false;
}

void HeadPlayer::record(VkCommandBuffer cmd, uint32_t slot, OffscreenTarget& target, const OrbitCamera& camera,
                        const glm::vec4& clear) {
  scene_->camera() = camera;
  if (!stream_.frames.empty()) scene_->head().update(slot, sequencer_.values(clock_.frame()));
  scene_->begin(cmd, target.extent(), target.colorAttachment(), target.depthAttachment(), clear);
  scene_->draw(cmd, slot, target.extent());
  target.end(cmd);
  const gpu::Attachment color = target.colorAttachment();
  gpu::imageBarrier(cmd, color.image, VK_IMAGE_ASPECT_COLOR_BIT, *color.state, gpu::state::FragmentRead);
  *color.state = gpu::state::FragmentRead;
}

}  // namespace facestyler::editor
