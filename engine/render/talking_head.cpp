#include "render/talking_head.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace facestyler {

namespace {
// Camera distance at zoom 1, in head radii: at the 30-degree field of view the
// frame's half-height is 3.2 x tan(15 degrees) = 0.86 radii, so the head (whose
// bounding sphere also holds the neck and the hair) fills the height.
constexpr float kFramingDistance = 3.2f;
}  // namespace

glm::mat4 OrbitCamera::viewProj(float aspect, const glm::vec3& center, float radius) const {
  const float distance = radius * kFramingDistance / std::max(zoom, 0.05f);
  const glm::vec3 eye =
      center + distance * glm::vec3(std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch));
  const glm::mat4 view = glm::lookAt(eye, center, glm::vec3(0, 1, 0));
  const glm::mat4 proj = glm::perspective(glm::radians(fovDegrees), aspect, distance * 0.2f, distance * 4.0f);
  return proj * view;
}

TalkingHead::TalkingHead(gpu::Context& ctx, const HeadAssets& assets, const AnimationRig& rig, VkFormat colorFormat,
                         VkFormat depthFormat, uint32_t framesInFlight)
    : environment_(ctx, colorFormat, depthFormat), head_(ctx, assets, rig, colorFormat, depthFormat, framesInFlight) {}

void TalkingHead::begin(VkCommandBuffer cmd, VkExtent2D extent, const gpu::Attachment& color,
                        const gpu::Attachment& depth, const glm::vec4& clearColor) {
  if (options_.textures == TextureMode::Standard) head_.recordTextureUploads(cmd);
  bool background = false;
  if (options_.environment) {
    environment_.prepare(cmd, extent);
    background = environment_.copyTo(cmd, color.image, *color.state);
  }
  if (background) gpu::beginPassLoad(cmd, extent, color, depth);
  else
    gpu::beginPass(cmd, extent, color, depth, clearColor);
}

void TalkingHead::draw(VkCommandBuffer cmd, uint32_t slot, VkExtent2D extent) const {
  const float aspect = float(extent.width) / float(std::max(extent.height, 1u));
  head_.draw(cmd, slot, viewProj_ ? *viewProj_ : camera_.viewProj(aspect, head_.center(), head_.radius()),
             options_.textured,
             options_.hair ? AnimatedHead::Head | (options_.bust ? AnimatedHead::Bust : 0u)
                           : AnimatedHead::Skin | AnimatedHead::Eyes);
}

glm::mat4 pinholeViewProj(float focalPx, uint32_t width, uint32_t height, const glm::vec3& translation) {
  // The tracker's camera space is x right, y down, z ahead; glm's is y up, z
  // behind: the head at `translation` there is at (x, -y, -z) here.
  const float fovy = 2.0f * std::atan(0.5f * float(height) / std::max(focalPx, 1e-3f));
  const float depth = std::max(translation.z, 0.05f);
  const glm::mat4 proj = glm::perspective(fovy, float(width) / float(std::max(height, 1u)), 0.2f * depth, 4.0f * depth);
  return proj * glm::translate(glm::mat4(1.0f), glm::vec3(translation.x, -translation.y, -translation.z));
}

}  // namespace facestyler
