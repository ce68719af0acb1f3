#include "head_view.h"

#include "bake/baker.h"
#include "gpu/context.h"
#include "gpu/upload.h"
#include "mesh/mesh_ops.h"

#include <algorithm>
#include <cmath>

namespace facestyler::editor {
namespace {

MeshPipelineOptions headOptions() {
  MeshPipelineOptions o;
  o.colorFormat = HeadView::kColorFormat;
  o.depthFormat = VK_FORMAT_D32_SFLOAT;
  o.cullMode = VK_CULL_MODE_NONE;  // both viewport conventions draw through it
  o.maxTextures = 8;
  return o;
}

// Weight 0 to 1 along u: dark blue, magenta, orange, yellow.
Image8 weightRamp() {
  Image8 ramp(256, 1);
  for (int x = 0; x < 256; ++x) {
    const float t = float(x) / 255.0f;
    uint8_t* p = ramp.at(x, 0);
    p[0] = uint8_t(255.0f * std::min(1.0f, 1.6f * t));
    p[1] = uint8_t(255.0f * t * t);
    p[2] = uint8_t(255.0f * (0.45f + 0.55f * std::sin(3.14159f * std::min(1.0f, t * 1.3f))) * (1.0f - t * t));
    p[3] = 255;
  }
  return ramp;
}

}  // namespace

HeadView::HeadView(gpu::Context& ctx)
    : ctx_(ctx),
      pipeline_(ctx, headOptions()),
      sampler_(gpu::createLinearSampler(ctx.vkDevice())),
      white_(gpu::uploadTexture(ctx, Image8(1, 1, 255))) {
  whiteSet_ = pipeline_.textureSet(white_.view(), sampler_.get());
  ramp_ = gpu::uploadTexture(ctx, weightRamp());
  rampSet_ = pipeline_.textureSet(ramp_.view(), sampler_.get());
}

void HeadView::setWeights(const TriangleMesh& skin, const VertexWeights& weights, size_t view) {
  ctx_.device().waitIdle();
  TriangleMesh m = skin;
  const bool have = view < weights.views && weights.weight.size() == m.vertices.size() * weights.views &&
                    weights.total.size() == m.vertices.size();
  // This view's raw weight (its share times the total), against what makes a texel seen.
  const float seen = BakeSettings{}.seenWeight;
  for (size_t v = 0; v < m.vertices.size(); ++v) {
    const float w = have ? std::clamp(weights.at(v, view) * weights.total[v] / seen, 0.0f, 1.0f) : 0.0f;
    m.vertices[v].uv = glm::vec2(0.5f / 256.0f + (255.0f / 256.0f) * w, 0.5f);
  }
  weighted_ = gpu::GpuMesh(ctx_, m);
}

void HeadView::setGeometry(const HeadAssets& assets) {
  ctx_.device().waitIdle();  // frames in flight may draw the old meshes
  skin_ = gpu::GpuMesh(ctx_, assets.skin);
  hair_ = assets.hair ? gpu::GpuMesh(ctx_, *assets.hair) : gpu::GpuMesh();
  leftEye_ = gpu::GpuMesh(ctx_, assets.leftEye);
  rightEye_ = gpu::GpuMesh(ctx_, assets.rightEye);
  const Bounds b = boundsOf(assets.skin);
  center_ = b.center();
  radius_ = 0.5f * glm::length(b.size());
}

void HeadView::setMaps(const HeadAssets& assets) {
  ctx_.device().waitIdle();
  const auto replace = [&](gpu::GpuImage& image, VkDescriptorSet& set, const Image8& pixels) {
    if (pixels.empty()) return;
    if (image && image.extent().width == uint32_t(pixels.width) && image.extent().height == uint32_t(pixels.height)) {
      gpu::Buffer staging(ctx_.device(), VkDeviceSize(pixels.pixels.size()), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                          gpu::MemoryUsage::Upload);
      staging.write(std::as_bytes(std::span(pixels.pixels)));
      ctx_.immediate([&](VkCommandBuffer cmd) {
        gpu::recordImageUpload(cmd, staging, image, gpu::state::ShaderRead, gpu::state::ShaderRead);
      });
      return;  // the set still names this image
    }
    image = gpu::uploadTexture(ctx_, pixels);
    set = pipeline_.textureSet(image.view(), sampler_.get());
  };
  replace(faceMap_, faceSet_, assets.faceMap);
  replace(hairMap_, hairSet_, assets.hairMap);
  replace(eyeMap_, eyeSet_, assets.eyeTexture);
}

void HeadView::draw(VkCommandBuffer cmd, const glm::mat4& clipFromModel, bool hair, Look look,
                    const glm::vec4& tint) const {
  if (!skin_) return;
  const bool textured = look == Look::Textured;
  shader_abi::MeshPush push{};
  push.mvp = clipFromModel;
  push.lightDir = textured ? glm::vec4(glm::normalize(glm::vec3(0.3f, 0.4f, 1.0f)), 0.75f) : glm::vec4(0, 0, 1, 1);
  const auto drawWith = [&](const gpu::GpuMesh& mesh, VkDescriptorSet set) {
    if (!mesh) return;
    if (!textured) set = VK_NULL_HANDLE;
    push.tint = glm::vec4(glm::vec3(tint), set ? 1.0f : 0.0f);
    pipeline_.bind(cmd, set ? set : whiteSet_);
    pipeline_.push(cmd, push);
    mesh.draw(cmd);
  };
  if (look == Look::Weights) {
    push.tint = glm::vec4(1.0f);
    pipeline_.bind(cmd, rampSet_);
    pipeline_.push(cmd, push);
    if (weighted_) weighted_.draw(cmd);
    return;
  }
  drawWith(skin_, faceSet_);
  drawWith(leftEye_, eyeSet_);
  drawWith(rightEye_, eyeSet_);
  if (hair) drawWith(hair_, hairSet_);
}

void HeadView::render(VkCommandBuffer cmd, OffscreenTarget& target, const glm::mat4& clipFromModel,
                      const glm::vec4& clear, bool imageViewport, bool hair, Look look, const glm::vec4& tint) const {
  target.begin(cmd, clear);
  if (imageViewport) gpu::setImageViewport(cmd, target.extent());
  draw(cmd, clipFromModel, hair, look, tint);
  target.end(cmd);
  const gpu::Attachment color = target.colorAttachment();
  gpu::imageBarrier(cmd, color.image, VK_IMAGE_ASPECT_COLOR_BIT, *color.state, gpu::state::FragmentRead);
  *color.state = gpu::state::FragmentRead;
}

}  // namespace facestyler::editor
