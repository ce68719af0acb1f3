#include "render/animated_head.h"

#include "core/error.h"
#include "embedded_shaders.h"
#include "gpu/context.h"
#include "gpu/upload.h"
#include "mesh/mesh_ops.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace facestyler {

void AnimatedHead::fillTexture(Texture& t, const Image8& image, uint8_t grey) {
  const Image8 placeholder = image.empty() ? Image8(4, 4, grey) : Image8{};
  const Image8& pixels = image.empty() ? placeholder : image;
  t.staging = gpu::Buffer(ctx_.device(), pixels.byteSize(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, gpu::MemoryUsage::Upload);
  t.staging.write(std::as_bytes(std::span(pixels.pixels)));
  t.image = gpu::uploadTexture(ctx_, t.staging, pixels.width, pixels.height);
}

AnimatedHead::Texture AnimatedHead::makeTexture(const Image8& image, uint8_t grey) {
  Texture t;
  fillTexture(t, image, grey);
  t.set = gpu::allocateDescriptorSet(ctx_.vkDevice(), pool_.get(), textureLayout_.get());
  gpu::writeCombinedImageSampler(ctx_.vkDevice(), t.set, 0, t.image.view(), sampler_.get());
  return t;
}

AnimatedHead::AnimatedHead(gpu::Context& ctx, const HeadAssets& assets, const AnimationRig& rig, VkFormat colorFormat,
                           VkFormat depthFormat, uint32_t framesInFlight)
    : ctx_(ctx) {
  if (rig.influences.size() != assets.skin.vertices.size() && rig.influences.size() > assets.skin.vertices.size())
    throw Error(ErrorKind::InvalidInput, "animation rig does not match the head mesh");
  const VkDevice dev = ctx.vkDevice();
  sampler_ = gpu::createLinearSampler(dev, VK_SAMPLER_ADDRESS_MODE_REPEAT);
  textureLayout_ = gpu::createDescriptorSetLayout(
      dev, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}});
  animationLayout_ =
      gpu::createDescriptorSetLayout(dev, {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
                                           {1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
                                           {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT}});
  pool_ = gpu::createDescriptorPool(dev, 5 + framesInFlight,
                                    {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 5},
                                     {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 2 * framesInFlight},
                                     {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, framesInFlight}});
  const VkDescriptorSetLayout sets[] = {textureLayout_.get(), animationLayout_.get()};
  layout_ = gpu::createPipelineLayout(dev, sets, sizeof(shader_abi::AnimatedPush));
  gpu::GraphicsPipelineDesc desc;
  desc.vertexSpirv = shaders::animated_vert;
  desc.fragmentSpirv = shaders::animated_frag;
  desc.layout = layout_.get();
  desc.vertexBindings = gpu::GpuMesh::bindings();
  desc.vertexAttributes = gpu::GpuMesh::attributes();
  desc.colorFormats = {colorFormat};
  desc.depthFormat = depthFormat;
  desc.cullMode = VK_CULL_MODE_NONE;
  desc.cache = ctx.pipelineCache();
  twoSided_ = gpu::createGraphicsPipeline(dev, desc);
  // Counter-clockwise from outside (the y-up viewport keeps the GL convention).
  desc.cullMode = VK_CULL_MODE_BACK_BIT;
  desc.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  desc.fragmentSpirv = shaders::animated_culled_frag;  // seen from outside only: one light to read
  pipeline_ = gpu::createGraphicsPipeline(dev, desc);
  hairBlended_ = assets.hairBlended;
  if (hairBlended_) {
    desc.blend = gpu::Blend::Alpha;
    desc.fragmentSpirv = shaders::animated_soft_frag;  // the only variant that discards
    desc.cullMode = VK_CULL_MODE_NONE;                 // where the shell overhangs, its inside shows
    blendedHair_ = gpu::createGraphicsPipeline(dev, desc);
  }
  if (assets.hair && hairBlended_) {
    // Opaque triangles first: drawn before the skin, they hide the skull from
    // early depth testing; only the soft rest is blended, last.
    TriangleMesh ordered = *assets.hair;
    const Image8& map = assets.hairMap;
    auto soft = [&](size_t t) {
      if (map.empty()) return false;
      glm::vec2 lo(1e9f), hi(-1e9f);
      for (int k = 0; k < 3; ++k) {
        const glm::vec2 uv = assets.hair->vertices[assets.hair->indices[t + size_t(k)]].uv;
        lo = glm::min(lo, uv);
        hi = glm::max(hi, uv);
      }
      const int x0 = int(std::floor(lo.x * float(map.width))) - 1, x1 = int(std::ceil(hi.x * float(map.width))) + 1;
      const int y0 = std::max(0, int(std::floor(lo.y * float(map.height))) - 1);
      const int y1 = std::min(map.height - 1, int(std::ceil(hi.y * float(map.height))) + 1);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
          if (map.at(((x % map.width) + map.width) % map.width, y)[3] < 250) return true;
      return false;
    };
    std::vector<uint32_t> opaque, rest;
    for (size_t t = 0; t + 2 < assets.hair->indices.size(); t += 3) {
      std::vector<uint32_t>& to = soft(t) ? rest : opaque;
      to.insert(to.end(), assets.hair->indices.begin() + std::ptrdiff_t(t),
                assets.hair->indices.begin() + std::ptrdiff_t(t + 3));
    }
    hairOpaqueIndices_ = uint32_t(opaque.size());
    ordered.indices = std::move(opaque);
    ordered.indices.insert(ordered.indices.end(), rest.begin(), rest.end());
    hair_ = gpu::GpuMesh(ctx, ordered);
  } else if (assets.hair) {
    hair_ = gpu::GpuMesh(ctx, *assets.hair);
  }

  skin_ = gpu::GpuMesh(ctx, assets.skin);
  leftEye_ = gpu::GpuMesh(ctx, assets.leftEye);
  rightEye_ = gpu::GpuMesh(ctx, assets.rightEye);
  if (assets.mouth) {
    if (assets.mouth->vertices.size() != rig.mouthInfluences.size())
      throw Error(ErrorKind::InvalidInput, "animation rig does not match the mouth mesh");
    mouth_ = gpu::GpuMesh(ctx, *assets.mouth);
  }
  if (assets.bust) bust_ = gpu::GpuMesh(ctx, *assets.bust);
  triangles_ = assets.skin.triangleCount() + assets.leftEye.triangleCount() + assets.rightEye.triangleCount() +
               (assets.hair ? assets.hair->triangleCount() : 0) + (assets.mouth ? assets.mouth->triangleCount() : 0) +
               (assets.bust ? assets.bust->triangleCount() : 0);
  face_ = makeTexture(assets.faceMap, 200);
  hairTexture_ = makeTexture(assets.hairMap, 60);
  eye_ = makeTexture(assets.eyeTexture, 240);
  mouthTexture_ = makeTexture(assets.mouthMap, 90);
  bustTexture_ = makeTexture(assets.bustMap, 110);

  // The skin drawn with cylinder UVs may have seam duplicates past the rig's
  // vertices: they take the influences of the vertex they copy.
  const std::vector<uint32_t> source = rigVertexOf(assets.skin, rig);
  std::vector<shader_abi::VertexInfluences> influences(assets.skin.vertices.size());
  for (size_t v = 0; v < influences.size(); ++v) influences[v] = rig.influences[source[v]];
  mouthInfluenceBase_ = uint32_t(influences.size());
  if (assets.mouth) influences.insert(influences.end(), rig.mouthInfluences.begin(), rig.mouthInfluences.end());
  rigBuffer_ = gpu::uploadBuffer(ctx, std::as_bytes(std::span(&rig.uniforms, 1)), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
  influenceBuffer_ = gpu::uploadBuffer(ctx, std::as_bytes(std::span(influences)), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  for (uint32_t i = 0; i < framesInFlight; ++i) {
    frameBuffers_.emplace_back(ctx.device(), sizeof(shader_abi::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                               gpu::MemoryUsage::Upload);
    std::memset(frameBuffers_.back().mapped(), 0, sizeof(shader_abi::FrameUniforms));
    VkDescriptorSet set = gpu::allocateDescriptorSet(dev, pool_.get(), animationLayout_.get());
    gpu::writeBuffer(dev, set, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, rigBuffer_.get());
    gpu::writeBuffer(dev, set, 1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frameBuffers_.back().get());
    gpu::writeBuffer(dev, set, 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, influenceBuffer_.get());
    animationSets_.push_back(set);
  }
  photoLight_ = assets.light;
  setLightMode(LightMode::Photo);
  for (uint32_t i = 0; i < framesInFlight; ++i) update(i, FapValues{});  // at rest, lit
  const Bounds b = boundsOf(assets.skin);
  center_ = b.center();
  radius_ = 0.5f * glm::length(b.size());
}

void AnimatedHead::update(uint32_t slot, const FapValues& values) {
  shader_abi::FrameUniforms u{};
  static_assert(sizeof(u.fap) == sizeof(float) * 68);
  std::memcpy(u.fap, values.data(), sizeof(u.fap));
  for (size_t k = 0; k < 9; ++k) u.light[k] = glm::vec4(light_.c[k], 0.0f);
  frameBuffers_[slot % frameBuffers_.size()].write(std::as_bytes(std::span(&u, 1)));
}

void AnimatedHead::setLightMode(LightMode mode) {
  lightMode_ = mode;
  light_ = sceneLight(mode, photoLight_);
}

void AnimatedHead::recordTextureUploads(VkCommandBuffer cmd) {
  for (Texture* t : {&face_, &hairTexture_, &eye_, &mouthTexture_, &bustTexture_})
    gpu::recordImageUpload(cmd, t->staging, t->image, gpu::state::ShaderRead, gpu::state::ShaderRead);
}

void AnimatedHead::setFaceMap(const Image8& image) {
  ctx_.device().waitIdle();  // the old map may be in use (the policy: gpu/device.h)
  fillTexture(face_, image, 200);
  gpu::writeCombinedImageSampler(ctx_.vkDevice(), face_.set, 0, face_.image.view(), sampler_.get());
}

void AnimatedHead::draw(VkCommandBuffer cmd, uint32_t slot, const glm::mat4& viewProj, bool textured,
                        uint32_t parts) const {
  const VkDescriptorSet animation = animationSets_[slot % animationSets_.size()];
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 1, 1, &animation, 0, nullptr);
  shader_abi::AnimatedPush push{};
  push.viewProj = viewProj;
  push.tint = textured ? glm::vec4(1.0f) : glm::vec4(0.85f, 0.75f, 0.68f, 0.0f);
  auto drawPart = [&](const Texture& t, const gpu::GpuMesh& mesh, uint32_t part, bool blended = false,
                      uint32_t firstIndex = 0, uint32_t indexCount = UINT32_MAX) {
    if (!mesh) return;
    // (The thesis's hair is seen from inside too; the shell's opaque core, a
    // closed cap over the skull, only from outside.)
    const bool twoSided = (part == FS_PART_HAIR && !blended && !hairBlended_) || part == FS_PART_MOUTH;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      blended    ? blendedHair_.get()
                      : twoSided ? twoSided_.get()
                                 : pipeline_.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &t.set, 0, nullptr);
    push.part = glm::uvec4(part, part == FS_PART_MOUTH ? mouthInfluenceBase_ : 0u, 0u, 0u);
    vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push),
                       &push);
    if (indexCount == UINT32_MAX) mesh.draw(cmd);
    else
      mesh.draw(cmd, firstIndex, indexCount);
  };
  // Nearest first, so early depth testing skips what they hide: opaque hair
  // over the skull, then the skin, then the eyes inside it; hair with soft
  // edges goes last, blended over what is under it (a shell: from outside one
  // layer faces the camera, so no sorting is needed).
  if ((parts & Hair) && !hairBlended_) drawPart(hairTexture_, hair_, FS_PART_HAIR);
  if ((parts & Hair) && hairBlended_) drawPart(hairTexture_, hair_, FS_PART_HAIR, false, 0, hairOpaqueIndices_);
  if (parts & Skin) drawPart(face_, skin_, FS_PART_SKIN);
  if (parts & Eyes) {
    drawPart(eye_, leftEye_, FS_PART_LEFT_EYE);
    drawPart(eye_, rightEye_, FS_PART_RIGHT_EYE);
  }
  if (parts & Mouth) drawPart(mouthTexture_, mouth_, FS_PART_MOUTH);  // inside the skin: seen through the lips only
  if (parts & Bust) drawPart(bustTexture_, bust_, FS_PART_BUST);
  if ((parts & Hair) && hairBlended_)
    drawPart(hairTexture_, hair_, FS_PART_HAIR, true, hairOpaqueIndices_, hair_.indexCount() - hairOpaqueIndices_);
}

size_t AnimatedHead::triangleCount() const { return triangles_; }

size_t AnimatedHead::textureBytes() const {
  return face_.staging.size() + hairTexture_.staging.size() + eye_.staging.size() + mouthTexture_.staging.size() +
         bustTexture_.staging.size();
}

}  // namespace facestyler
