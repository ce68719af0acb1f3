#include "fps_overlay.h"

#include "gpu/context.h"
#include "gpu/upload.h"
#include "image/tiny_text.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <string>

namespace facestyler::viewer {
namespace {
MeshPipelineOptions overlayOptions(VkFormat color, VkFormat depth) {
  MeshPipelineOptions o;
  o.colorFormat = color;
  o.depthFormat = depth;
  o.cullMode = VK_CULL_MODE_NONE;
  o.maxTextures = 1;
  return o;
}
}  // namespace

FpsOverlay::FpsOverlay(gpu::Context& ctx, VkFormat colorFormat, VkFormat depthFormat)
    : pipeline_(ctx, overlayOptions(colorFormat, depthFormat)),
      quad_(ctx, makeQuad(1.0f, 1.0f)),
      texture_(gpu::uploadTexture(ctx, Image8(kWidth, kHeight, 0))),
      staging_(ctx.device(), VkDeviceSize(kWidth) * kHeight * 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
               gpu::MemoryUsage::Upload),
      sampler_(gpu::createNearestSampler(ctx.vkDevice())) {
  set_ = pipeline_.textureSet(texture_.view(), sampler_.get());
}

void FpsOverlay::setFps(double fps) {
  const int value = int(std::lround(fps));
  if (value == shown_) return;
  shown_ = value;
  Image8 img(kWidth, kHeight);
  for (size_t i = 0; i < img.pixels.size(); i += 4) img.pixels[i + 3] = 255;  // a black plate
  drawTinyText(img, 3, 3, std::to_string(value), 2, {255, 230, 80});
  staging_.write(std::as_bytes(std::span(img.pixels)));
  dirty_ = true;
}

void FpsOverlay::recordUpload(VkCommandBuffer cmd) {
  if (!dirty_) return;
  gpu::recordImageUpload(cmd, staging_, texture_, gpu::state::ShaderRead, gpu::state::ShaderRead);
  dirty_ = false;
}

void FpsOverlay::draw(VkCommandBuffer cmd, VkExtent2D extent) const {
  // Pixel space, y up (the scene's viewport); the plate twice its texel size in the top-left corner.
  const float w = float(extent.width), h = float(extent.height);
  const glm::mat4 ortho = glm::ortho(0.0f, w, 0.0f, h, -1.0f, 1.0f);
  const float sx = kWidth * 2.0f, sy = kHeight * 2.0f;
  const glm::mat4 model = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(8.0f + sx * 0.5f, h - 8.0f - sy * 0.5f, 0.0f)),
                                     glm::vec3(sx, sy, 1.0f));
  shader_abi::MeshPush push{};
  push.mvp = ortho * model;
  push.lightDir = glm::vec4(0, 0, 1, 1);  // ambient 1: unlit
  push.tint = glm::vec4(1.0f);
  pipeline_.bind(cmd, set_);
  pipeline_.push(cmd, push);
  quad_.draw(cmd);
}

}  // namespace facestyler::viewer
