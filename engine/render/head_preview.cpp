#include "render/head_preview.h"

#include "gpu/context.h"
#include "render/offscreen_target.h"
#include "render/talking_head.h"

namespace facestyler {

namespace {

Image8 renderStill(gpu::Context& ctx, TalkingHead& scene, OffscreenTarget& target, float yawDegrees,
                   const FapValues& values) {
  scene.camera().yaw = glm::radians(yawDegrees);
  scene.head().update(0, values);
  ctx.immediate([&](VkCommandBuffer cmd) {
    scene.begin(cmd, target.extent(), target.colorAttachment(), target.depthAttachment(),
                glm::vec4(0.18f, 0.2f, 0.24f, 1.0f));
    scene.draw(cmd, 0, target.extent());
    target.end(cmd);
  });
  return target.readColor(ctx);
}

}  // namespace

Image8 renderHeadPreview(gpu::Context& ctx, const HeadAssets& assets, const AnimationRig& rig, float yawDegrees,
                         uint32_t size, const FapValues& values) {
  OffscreenTarget target(ctx, size, size);
  TalkingHead scene(ctx, assets, rig, VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_D32_SFLOAT, 1);
  return renderStill(ctx, scene, target, yawDegrees, values);
}

Image8 renderHeadStill(gpu::Context& ctx, const HeadAssets& assets, const AnimationRig& rig, float yawDegrees,
                       float pitchDegrees, uint32_t size, const FapValues& values) {
  OffscreenTarget target(ctx, size, size);
  TalkingHead scene(ctx, assets, rig, VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_D32_SFLOAT, 1);
  scene.camera().pitch = glm::radians(pitchDegrees);
  return renderStill(ctx, scene, target, yawDegrees, values);
}

std::vector<Image8> renderHeadPreviews(gpu::Context& ctx, const HeadAssets& assets, const AnimationRig& rig,
                                       std::span<const float> yawDegrees, uint32_t size) {
  OffscreenTarget target(ctx, size, size);
  TalkingHead scene(ctx, assets, rig, VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_D32_SFLOAT, 1);
  std::vector<Image8> out;
  for (float yaw : yawDegrees) out.push_back(renderStill(ctx, scene, target, yaw, FapValues{}));
  return out;
}

}  // namespace facestyler
