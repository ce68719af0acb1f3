#include "render/head_scene.h"

#include "gpu/context.h"
#include "gpu/upload.h"
#include "mesh/mesh_ops.h"
#include "render/offscreen_target.h"

#include <glm/gtc/matrix_transform.hpp>

namespace facestyler {
namespace {

MeshPipelineOptions options(VkFormat color, VkFormat depth) {
  MeshPipelineOptions o;
  o.colorFormat = color;
  o.depthFormat = depth;
  o.cullMode = VK_CULL_MODE_NONE;  // the hair shell and eyelids are seen from both sides
  return o;
}

Image8 orPlaceholder(const Image8& image, uint8_t grey) { return image.empty() ? Image8(4, 4, grey) : image; }

}  // namespace

HeadScene::HeadScene(gpu::Context& ctx, const HeadAssets& assets, VkFormat colorFormat, VkFormat depthFormat)
    : pipeline_(ctx, options(colorFormat, depthFormat)),
      repeatU_(gpu::createLinearSampler(ctx.vkDevice(), VK_SAMPLER_ADDRESS_MODE_REPEAT)),
      skin_(ctx, assets.skin),
      leftEye_(ctx, assets.leftEye),
      rightEye_(ctx, assets.rightEye),
      faceMap_(gpu::uploadTexture(ctx, orPlaceholder(assets.faceMap, 200))),
      hairMap_(gpu::uploadTexture(ctx, orPlaceholder(assets.hairMap, 60))),
      eyeTexture_(gpu::uploadTexture(ctx, orPlaceholder(assets.eyeTexture, 240))) {
  if (assets.hair) hair_ = GpuMesh(ctx, *assets.hair);
  faceSet_ = pipeline_.textureSet(faceMap_.view(), repeatU_.get());
  hairSet_ = pipeline_.textureSet(hairMap_.view(), repeatU_.get());
  eyeSet_ = pipeline_.textureSet(eyeTexture_.view(), repeatU_.get());
  const Bounds b = boundsOf(assets.skin);
  center_ = b.center();
  radius_ = 0.5f * glm::length(b.size());
}

void HeadScene::draw(VkCommandBuffer cmd, const glm::mat4& viewProj, const glm::mat4& model, bool textured) const {
  const glm::vec3 worldLight = glm::normalize(glm::vec3(0.3f, 0.5f, 1.0f));
  shader_abi::MeshPush push{};
  push.mvp = viewProj * model;
  push.lightDir = glm::vec4(glm::transpose(glm::mat3(model)) * worldLight, 0.45f);
  push.tint = textured ? glm::vec4(1.0f) : glm::vec4(0.85f, 0.75f, 0.68f, 0.0f);
  auto drawWith = [&](VkDescriptorSet set, const GpuMesh& mesh) {
    pipeline_.bind(cmd, set);
    pipeline_.push(cmd, push);
    mesh.draw(cmd);
  };
  drawWith(faceSet_, skin_);
  drawWith(eyeSet_, leftEye_);
  drawWith(eyeSet_, rightEye_);
  if (hair_) drawWith(hairSet_, hair_);
}

Image8 renderHeadPreview(gpu::Context& ctx, const HeadAssets& assets, float yawDegrees, uint32_t size) {
  OffscreenTarget target(ctx, size, size);
  HeadScene scene(ctx, assets, VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_D32_SFLOAT);
  const glm::vec3 c = scene.center();
  const float distance = scene.radius() * 3.2f;
  const float yaw = glm::radians(yawDegrees);
  const glm::vec3 eye = c + distance * glm::vec3(std::sin(yaw), 0.05f, std::cos(yaw));
  const glm::mat4 view = glm::lookAt(eye, c, glm::vec3(0, 1, 0));
  const glm::mat4 proj = glm::perspective(glm::radians(30.0f), 1.0f, distance * 0.3f, distance * 3.0f);
  ctx.immediate([&](VkCommandBuffer cmd) {
    target.begin(cmd, glm::vec4(0.18f, 0.2f, 0.24f, 1.0f));
    scene.draw(cmd, proj * view, glm::mat4(1.0f));
    target.end(cmd);
  });
  return target.readColor(ctx);
}

}  // namespace facestyler
