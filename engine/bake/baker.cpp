#include "bake/baker.h"

#include "core/error.h"
#include "embedded_shaders.h"
#include "gpu/barrier.h"
#include "gpu/buffer.h"
#include "gpu/context.h"
#include "gpu/query_pool.h"
#include "gpu/readback.h"
#include "gpu/upload.h"
#include "mesh/mesh_ops.h"
#include "render/gpu_mesh.h"
#include "render/render_pass.h"
#include "shader_abi.h"

#include <algorithm>
#include <cstring>

namespace facestyler {
namespace {

constexpr VkFormat kAccumFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr uint32_t kViewsPerPass = FS_BAKE_VIEWS_PER_PASS;

uint32_t groups(uint32_t n) { return (n + 7) / 8; }

void beginDepthOnly(VkCommandBuffer cmd, const gpu::GpuImage& depth, VkAttachmentLoadOp load) {
  VkRenderingAttachmentInfo d{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  d.imageView = depth.view();
  d.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  d.loadOp = load;
  d.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  d.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
  info.renderArea = {{0, 0}, depth.extent()};
  info.layerCount = 1;
  info.pDepthAttachment = &d;
  vkCmdBeginRendering(cmd, &info);
  setImageViewport(cmd, depth.extent());
}

void beginBakePass(VkCommandBuffer cmd, const gpu::GpuImage& accum, const gpu::GpuImage& depth, bool first) {
  VkRenderingAttachmentInfo c{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  c.imageView = accum.view();
  c.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  c.loadOp = first ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
  c.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  c.clearValue.color = {{0, 0, 0, 0}};
  VkRenderingAttachmentInfo d{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  d.imageView = depth.view();
  d.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  d.loadOp = first ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
  d.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  d.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
  info.renderArea = {{0, 0}, accum.extent()};
  info.layerCount = 1;
  info.colorAttachmentCount = 1;
  info.pColorAttachments = &c;
  info.pDepthAttachment = &d;
  vkCmdBeginRendering(cmd, &info);
  setImageViewport(cmd, accum.extent());
}

}  // namespace

Baker::Baker(gpu::Context& ctx) : ctx_(ctx) {
  const VkDevice dev = ctx.vkDevice();
  linear_ = gpu::createLinearSampler(dev);
  nearest_ = gpu::createNearestSampler(dev);

  depthLayout_ = gpu::createPipelineLayout(dev, {}, sizeof(shader_abi::DepthPush), VK_SHADER_STAGE_VERTEX_BIT);
  gpu::GraphicsPipelineDesc depth;
  depth.vertexSpirv = shaders::depth_vert;
  depth.fragmentSpirv = shaders::depth_frag;
  depth.layout = depthLayout_.get();
  depth.vertexBindings = GpuMesh::bindings();
  depth.vertexAttributes = {GpuMesh::attributes()[0]};
  depth.depthFormat = kDepthFormat;
  depthPipeline_ = gpu::createGraphicsPipeline(dev, depth);

  bakeSetLayout_ = gpu::createDescriptorSetLayout(
      dev, {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},
            {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT, kViewsPerPass},
            {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT, kViewsPerPass}});
  const VkDescriptorSetLayout bakeSets[] = {bakeSetLayout_.get()};
  bakeLayout_ = gpu::createPipelineLayout(dev, bakeSets, 0);
  gpu::GraphicsPipelineDesc bake;
  bake.vertexSpirv = shaders::bake_vert;
  bake.fragmentSpirv = shaders::bake_frag;
  bake.layout = bakeLayout_.get();
  bake.vertexBindings = {{0, sizeof(CylinderVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  bake.vertexAttributes = {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(CylinderVertex, position))},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(CylinderVertex, normal))},
      {2, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(CylinderVertex, cylinder))},
  };
  bake.colorFormats = {kAccumFormat};
  bake.depthFormat = kDepthFormat;
  bake.blend = gpu::Blend::Additive;
  bakeFirst_ = gpu::createGraphicsPipeline(dev, bake);
  bake.depthCompare = VK_COMPARE_OP_EQUAL;
  bake.depthWrite = false;
  bakeMore_ = gpu::createGraphicsPipeline(dev, bake);

  twoImageLayout_ = gpu::createDescriptorSetLayout(
      dev, {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
            {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}});
  upLayout_ = gpu::createDescriptorSetLayout(
      dev, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
            {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}});
  encodeLayout_ = gpu::createDescriptorSetLayout(
      dev, {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
            {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
            {2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}});
  const VkDescriptorSetLayout two[] = {twoImageLayout_.get()};
  const VkDescriptorSetLayout up[] = {upLayout_.get()};
  const VkDescriptorSetLayout enc[] = {encodeLayout_.get()};
  twoImagePipelineLayout_ = gpu::createPipelineLayout(dev, two, sizeof(float), VK_SHADER_STAGE_COMPUTE_BIT);
  upPipelineLayout_ = gpu::createPipelineLayout(dev, up, 0);
  encodePipelineLayout_ = gpu::createPipelineLayout(dev, enc, sizeof(float), VK_SHADER_STAGE_COMPUTE_BIT);
  initPipeline_ = gpu::createComputePipeline(dev, twoImagePipelineLayout_.get(), shaders::pushpull_init_comp);
  downPipeline_ = gpu::createComputePipeline(dev, twoImagePipelineLayout_.get(), shaders::pushpull_down_comp);
  upPipeline_ = gpu::createComputePipeline(dev, upPipelineLayout_.get(), shaders::pushpull_up_comp);
  encodePipeline_ = gpu::createComputePipeline(dev, encodePipelineLayout_.get(), shaders::encode_srgb_comp);
}

BakeResult Baker::bake(const TriangleMesh& surface, const TriangleMesh& occluders, const CylinderProjection& cylinder,
                       std::span<const BakeView> views, const BakeSettings& settings) {
  if (views.empty()) throw Error(ErrorKind::InvalidInput, "bake: no view has a photograph");
  for (const BakeView& v : views)
    if (!v.photo) throw Error(ErrorKind::InvalidInput, "bake: a view has no photograph");
  if (settings.size < 16 || settings.size > 16384) throw Error(ErrorKind::Limit, "bake: map size must be 16..16384");
  const VkDevice dev = ctx_.vkDevice();
  const uint32_t size = settings.size;

  // Geometry.
  const GpuMesh occluderMesh(ctx_, occluders);
  const std::vector<CylinderVertex> unrolled = unrollOntoCylinder(surface, cylinder);
  const gpu::Buffer unrolledBuffer = gpu::uploadBuffer(ctx_, std::as_bytes(std::span(unrolled)),
                                                       VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  const Bounds bounds = boundsOf(occluders);
  const glm::vec3 center = bounds.center();
  const float radius = 0.5f * glm::length(bounds.size()) * 1.05f + 1e-6f;

  // Images.
  std::vector<gpu::GpuImage> depthMaps;
  for (size_t i = 0; i < views.size(); ++i)
    depthMaps.emplace_back(ctx_.device(), gpu::ImageDesc{settings.depthMapSize, settings.depthMapSize, kDepthFormat,
                                                          VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
                                                              VK_IMAGE_USAGE_SAMPLED_BIT});
  const gpu::GpuImage accum(ctx_.device(), {size, size, kAccumFormat,
                                            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT});
  const gpu::GpuImage bakeDepth(ctx_.device(), {size, size, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT});
  std::vector<gpu::GpuImage> levels;
  for (uint32_t s = size; ; s = std::max(1u, s / 2)) {
    levels.emplace_back(ctx_.device(), gpu::ImageDesc{s, s, kAccumFormat,
                                                      VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT});
    if (s == 1 || !settings.fillHoles) break;
  }
  const gpu::GpuImage output(ctx_.device(), {size, size, VK_FORMAT_R8G8B8A8_UNORM,
                                             VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
  const gpu::Buffer readback = gpu::createReadbackBuffer(ctx_.device(), output);

  // Per-pass uniforms and descriptors.
  const uint32_t passes = uint32_t((views.size() + kViewsPerPass - 1) / kViewsPerPass);
  const uint32_t levelCount = uint32_t(levels.size());
  const gpu::DescriptorPool pool = gpu::createDescriptorPool(
      dev, passes + 2 * levelCount + 2,
      {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, passes},
       {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, passes * 2 * kViewsPerPass + levelCount},
       {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 4 * levelCount + 8}});
  std::vector<gpu::Buffer> uniforms;
  std::vector<VkDescriptorSet> bakeSets;
  std::vector<glm::mat4> depthClips;
  for (const BakeView& v : views) depthClips.push_back(v.projection.depthClipFromModel(center, radius));
  for (uint32_t p = 0; p < passes; ++p) {
    shader_abi::BakeUniforms u{};
    const uint32_t first = p * kViewsPerPass;
    const uint32_t count = std::min<uint32_t>(kViewsPerPass, uint32_t(views.size()) - first);
    u.counts = glm::vec4(float(count), 0, 0, 0);
    VkDescriptorSet set = gpu::allocateDescriptorSet(dev, pool.get(), bakeSetLayout_.get());
    for (uint32_t k = 0; k < kViewsPerPass; ++k) {
      const uint32_t vi = first + std::min(k, count - 1);  // unused slots repeat a valid view
      if (k < count) {
        u.views[k].imageFromModel = views[vi].projection.imageFromModel;
        u.views[k].clipFromModel = depthClips[vi];
        u.views[k].forward = glm::vec4(views[vi].projection.forward, settings.depthBias);
        u.views[k].params = glm::vec4(settings.edgeFalloff, settings.facingExponent, 0, 0);
      }
      gpu::writeCombinedImageSampler(dev, set, 1, views[vi].photo->view(), linear_.get(), k);
      gpu::writeCombinedImageSampler(dev, set, 2, depthMaps[vi].view(), nearest_.get(), k);
    }
    uniforms.emplace_back(ctx_.device(), sizeof(u), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, gpu::MemoryUsage::Upload);
    uniforms.back().write(std::as_bytes(std::span(&u, 1)));
    gpu::writeBuffer(dev, set, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniforms.back().get());
    bakeSets.push_back(set);
  }
  auto twoImageSet = [&](VkDescriptorSetLayout layout, const gpu::GpuImage& a, const gpu::GpuImage& b) {
    VkDescriptorSet set = gpu::allocateDescriptorSet(dev, pool.get(), layout);
    gpu::writeStorageImage(dev, set, 0, a.view());
    gpu::writeStorageImage(dev, set, 1, b.view());
    return set;
  };
  const VkDescriptorSet initSet = twoImageSet(twoImageLayout_.get(), accum, levels[0]);
  std::vector<VkDescriptorSet> downSets, upSets;
  for (uint32_t k = 0; k + 1 < levelCount; ++k) {
    downSets.push_back(twoImageSet(twoImageLayout_.get(), levels[k], levels[k + 1]));
    VkDescriptorSet up = gpu::allocateDescriptorSet(dev, pool.get(), upLayout_.get());
    gpu::writeCombinedImageSampler(dev, up, 0, levels[k + 1].view(), linear_.get(), 0, VK_IMAGE_LAYOUT_GENERAL);
    gpu::writeStorageImage(dev, up, 1, levels[k].view());
    upSets.push_back(up);
  }
  VkDescriptorSet encodeSet = gpu::allocateDescriptorSet(dev, pool.get(), encodeLayout_.get());
  gpu::writeStorageImage(dev, encodeSet, 0, levels[0].view());
  gpu::writeStorageImage(dev, encodeSet, 1, accum.view());
  gpu::writeStorageImage(dev, encodeSet, 2, output.view());

  gpu::TimestampPool timer(ctx_.device(), 2);
  ctx_.immediate([&](VkCommandBuffer cmd) {
    timer.reset(cmd);
    timer.write(cmd, 0, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
    // 1. Depth maps.
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, depthPipeline_.get());
    for (size_t i = 0; i < views.size(); ++i) {
      gpu::imageBarrier(cmd, depthMaps[i].get(), VK_IMAGE_ASPECT_DEPTH_BIT, gpu::state::Undefined,
                        gpu::state::DepthAttachment);
      beginDepthOnly(cmd, depthMaps[i], VK_ATTACHMENT_LOAD_OP_CLEAR);
      const shader_abi::DepthPush push{depthClips[i]};
      vkCmdPushConstants(cmd, depthLayout_.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
      occluderMesh.draw(cmd);
      vkCmdEndRendering(cmd);
      gpu::imageBarrier(cmd, depthMaps[i].get(), VK_IMAGE_ASPECT_DEPTH_BIT, gpu::state::DepthAttachment,
                        gpu::state::DepthRead);
    }
    // 2. Projective blending onto the cylinder.
    gpu::imageBarrier(cmd, accum.get(), VK_IMAGE_ASPECT_COLOR_BIT, gpu::state::Undefined, gpu::state::ColorAttachment);
    gpu::imageBarrier(cmd, bakeDepth.get(), VK_IMAGE_ASPECT_DEPTH_BIT, gpu::state::Undefined,
                      gpu::state::DepthAttachment);
    const VkBuffer vb = unrolledBuffer.get();
    const VkDeviceSize offset = 0;
    for (uint32_t p = 0; p < passes; ++p) {
      if (p > 0) {
        gpu::imageBarrier(cmd, accum.get(), VK_IMAGE_ASPECT_COLOR_BIT, gpu::state::ColorAttachment,
                          gpu::state::ColorAttachment);
        gpu::imageBarrier(cmd, bakeDepth.get(), VK_IMAGE_ASPECT_DEPTH_BIT, gpu::state::DepthAttachment,
                          gpu::state::DepthAttachment);
      }
      beginBakePass(cmd, accum, bakeDepth, p == 0);
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p == 0 ? bakeFirst_.get() : bakeMore_.get());
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, bakeLayout_.get(), 0, 1, &bakeSets[p], 0, nullptr);
      vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
      vkCmdDraw(cmd, uint32_t(unrolled.size()), 1, 0, 0);
      vkCmdEndRendering(cmd);
    }
    // 3. Fill what no view saw (push-pull), encode to 8-bit sRGB.
    gpu::imageBarrier(cmd, accum.get(), VK_IMAGE_ASPECT_COLOR_BIT, gpu::state::ColorAttachment,
                      gpu::state::ComputeReadWrite);
    for (const gpu::GpuImage& level : levels)
      gpu::imageBarrier(cmd, level.get(), VK_IMAGE_ASPECT_COLOR_BIT, gpu::state::Undefined,
                        gpu::state::ComputeReadWrite);
    gpu::imageBarrier(cmd, output.get(), VK_IMAGE_ASPECT_COLOR_BIT, gpu::state::Undefined, gpu::state::ComputeReadWrite);
    auto dispatch = [&](VkPipeline pipeline, VkPipelineLayout layout, VkDescriptorSet set, uint32_t extent) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
      if (layout != upPipelineLayout_.get())
        vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(float), &settings.seenWeight);
      vkCmdDispatch(cmd, groups(extent), groups(extent), 1);
      gpu::computeToComputeBarrier(cmd);
    };
    dispatch(initPipeline_.get(), twoImagePipelineLayout_.get(), initSet, size);
    for (uint32_t k = 0; k + 1 < levelCount; ++k)
      dispatch(downPipeline_.get(), twoImagePipelineLayout_.get(), downSets[k], levels[k + 1].desc().width);
    for (uint32_t k = levelCount - 1; k-- > 0;)
      dispatch(upPipeline_.get(), upPipelineLayout_.get(), upSets[k], levels[k].desc().width);
    dispatch(encodePipeline_.get(), encodePipelineLayout_.get(), encodeSet, size);
    gpu::recordReadback(cmd, output, gpu::state::ComputeReadWrite, readback);
    timer.write(cmd, 1, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT);
  });
  BakeResult result;
  result.map = gpu::unpackImage8(readback, output);
  result.gpuMs = timer.elapsedMs(0, 1);
  return result;
}

}  // namespace facestyler
