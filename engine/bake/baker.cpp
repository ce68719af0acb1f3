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

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <cstdlib>

namespace facestyler {
namespace {

// The blend target: 8-bit sRGB (blending happens in linear light; a quarter of
// the memory traffic of a float target), alpha = confidence (coverage / seen).
constexpr VkFormat kAccumFormat = VK_FORMAT_R8G8B8A8_SRGB;
constexpr VkFormat kLevelFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr uint32_t kViewsPerPass = FS_BAKE_VIEWS_PER_PASS;

// One vertex of the unrolled mesh as bake.vert reads it.
struct BakeVertex {
  glm::vec4 cylinder;  // u, v, depth, coverage (total raw weight)
  glm::vec4 uv[4];     // texture coordinate in the pass's views, two per vec4
  glm::vec4 weight[2];
};
static_assert(sizeof(BakeVertex) == 112);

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

void beginBlendPass(VkCommandBuffer cmd, const gpu::GpuImage& accum, const gpu::GpuImage& depth, bool first) {
  VkRenderingAttachmentInfo c{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  c.imageView = accum.view();
  c.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  c.loadOp = first ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
  c.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  c.clearValue.color = {{0, 0, 0, 0}};
  VkRenderingAttachmentInfo d{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  d.imageView = depth.view();
  d.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  d.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;  // from the depth pre-pass
  d.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
  info.renderArea = {{0, 0}, accum.extent()};
  info.layerCount = 1;
  info.colorAttachmentCount = 1;
  info.pColorAttachments = &c;
  info.pDepthAttachment = &d;
  vkCmdBeginRendering(cmd, &info);
  setImageViewport(cmd, accum.extent());
}

glm::vec3 boundsCenter(const Bounds& b) { return b.center(); }
float boundsRadius(const Bounds& b) { return 0.5f * glm::length(b.size()) * 1.05f + 1e-6f; }

}  // namespace

Baker::Baker(gpu::Context& ctx) : ctx_(ctx) {
  const VkDevice dev = ctx.vkDevice();
  linear_ = gpu::createLinearSampler(dev);

  depthLayout_ = gpu::createPipelineLayout(dev, {}, sizeof(shader_abi::DepthPush), VK_SHADER_STAGE_VERTEX_BIT);
  gpu::GraphicsPipelineDesc depth;
  depth.vertexSpirv = shaders::depth_vert;
  depth.fragmentSpirv = shaders::depth_frag;
  depth.layout = depthLayout_.get();
  depth.vertexBindings = GpuMesh::bindings();
  depth.vertexAttributes = {GpuMesh::attributes()[0]};
  depth.depthFormat = kDepthFormat;
  depthPipeline_ = gpu::createGraphicsPipeline(dev, depth);

  photoLayout_ = gpu::createDescriptorSetLayout(
      dev, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT, kViewsPerPass}});
  const VkDescriptorSetLayout photoSets[] = {photoLayout_.get()};
  bakeLayout_ = gpu::createPipelineLayout(dev, photoSets, sizeof(float), VK_SHADER_STAGE_FRAGMENT_BIT);
  gpu::GraphicsPipelineDesc bake;
  bake.vertexSpirv = shaders::bake_vert;
  bake.layout = bakeLayout_.get();
  bake.vertexBindings = {{0, sizeof(BakeVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  bake.vertexAttributes.push_back({0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(BakeVertex, cylinder))});
  for (uint32_t i = 0; i < 4; ++i)
    bake.vertexAttributes.push_back(
        {1 + i, 0, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(BakeVertex, uv) + i * sizeof(glm::vec4))});
  for (uint32_t i = 0; i < 2; ++i)
    bake.vertexAttributes.push_back(
        {5 + i, 0, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(BakeVertex, weight) + i * sizeof(glm::vec4))});
  bake.depthFormat = kDepthFormat;
  // Depth pre-pass: the outermost surface of every texel, so the blend shades
  // each texel once however many layers (ears, lips, mouth) overlap there.
  gpu::GraphicsPipelineDesc prepass = bake;
  prepass.fragmentSpirv = shaders::depth_frag;
  bakePrepass_ = gpu::createGraphicsPipeline(dev, prepass);
  bake.fragmentSpirv = shaders::bake_frag;
  bake.colorFormats = {kAccumFormat};
  bake.depthCompare = VK_COMPARE_OP_EQUAL;
  bake.depthWrite = false;
  for (uint32_t n = 1; n <= kViewsPerPass; ++n) {
    // The first pass writes each texel once (no blending: an sRGB blend costs a
    // read, decode and encode per fragment); later passes of 8 views add to it.
    bake.blend = gpu::Blend::None;
    bake.fragmentConstants = {int32_t(n), 1};
    firstPass_[n - 1] = gpu::createGraphicsPipeline(dev, bake);
    bake.blend = gpu::Blend::Additive;
    bake.fragmentConstants = {int32_t(n), 0};
    laterPass_[n - 1] = gpu::createGraphicsPipeline(dev, bake);
  }

  twoImageLayout_ = gpu::createDescriptorSetLayout(
      dev, {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
            {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}});
  firstLayout_ = gpu::createDescriptorSetLayout(
      dev, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
            {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}});
  upLayout_ = gpu::createDescriptorSetLayout(
      dev, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
            {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}});
  finalLayout_ = gpu::createDescriptorSetLayout(
      dev, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
            {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
            {2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
            {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}});
  std::vector<float> table(1025);
  for (size_t i = 0; i < table.size(); ++i) {
    const double s = double(i) / 1024.0, c = s * s;  // indexed by sqrt(linear)
    table[i] = float(c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055);
  }
  srgbTable_ = gpu::uploadBuffer(ctx, std::as_bytes(std::span(table)), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  const VkDescriptorSetLayout two[] = {twoImageLayout_.get()};
  const VkDescriptorSetLayout up[] = {upLayout_.get()};
  const VkDescriptorSetLayout fin[] = {finalLayout_.get()};
  const VkDescriptorSetLayout first[] = {firstLayout_.get()};
  twoImagePipelineLayout_ = gpu::createPipelineLayout(dev, two, sizeof(float), VK_SHADER_STAGE_COMPUTE_BIT);
  upPipelineLayout_ = gpu::createPipelineLayout(dev, up, 0);
  finalPipelineLayout_ = gpu::createPipelineLayout(dev, fin, sizeof(float), VK_SHADER_STAGE_COMPUTE_BIT);
  firstPipelineLayout_ = gpu::createPipelineLayout(dev, first, sizeof(float), VK_SHADER_STAGE_COMPUTE_BIT);
  firstPipeline_ = gpu::createComputePipeline(dev, firstPipelineLayout_.get(), shaders::pushpull_first_comp);
  downPipeline_ = gpu::createComputePipeline(dev, twoImagePipelineLayout_.get(), shaders::pushpull_down_comp);
  upPipeline_ = gpu::createComputePipeline(dev, upPipelineLayout_.get(), shaders::pushpull_up_comp);
  finalPipeline_ = gpu::createComputePipeline(dev, finalPipelineLayout_.get(), shaders::pushpull_final_comp);
}

std::vector<DepthMap> Baker::renderDepthMaps(const TriangleMesh& occluders, std::span<const BakeView> views,
                                             uint32_t size, double* gpuMs) {
  const GpuMesh mesh(ctx_, occluders);
  const Bounds bounds = boundsOf(occluders);
  std::vector<gpu::GpuImage> images;
  std::vector<gpu::Buffer> buffers;
  std::vector<DepthMap> maps(views.size());
  for (size_t i = 0; i < views.size(); ++i) {
    images.emplace_back(ctx_.device(), gpu::ImageDesc{size, size, kDepthFormat,
                                                      VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
                                                          VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    buffers.push_back(gpu::createReadbackBuffer(ctx_.device(), images.back()));
    maps[i].size = size;
    maps[i].clipFromModel = views[i].projection.depthClipFromModel(boundsCenter(bounds), boundsRadius(bounds));
  }
  gpu::TimestampPool timer(ctx_.device(), 2);
  ctx_.immediate([&](VkCommandBuffer cmd) {
    timer.reset(cmd);
    timer.write(cmd, 0, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, depthPipeline_.get());
    for (size_t i = 0; i < views.size(); ++i) {
      gpu::imageBarrier(cmd, images[i].get(), VK_IMAGE_ASPECT_DEPTH_BIT, gpu::state::Undefined,
                        gpu::state::DepthAttachment);
      beginDepthOnly(cmd, images[i], VK_ATTACHMENT_LOAD_OP_CLEAR);
      const shader_abi::DepthPush push{maps[i].clipFromModel};
      vkCmdPushConstants(cmd, depthLayout_.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
      mesh.draw(cmd);
      vkCmdEndRendering(cmd);
      gpu::recordReadback(cmd, images[i], gpu::state::DepthAttachment, buffers[i]);
    }
    timer.write(cmd, 1, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT);
  });
  for (size_t i = 0; i < views.size(); ++i) maps[i].depth = gpu::unpackFloats(buffers[i], images[i]);
  if (gpuMs) *gpuMs = timer.elapsedMs(0, 1).value_or(-1.0);
  return maps;
}

BakeResult Baker::bake(const TriangleMesh& surface, const TriangleMesh& occluders, const CylinderProjection& cylinder,
                       std::span<const BakeView> views, const BakeSettings& settings) {
  if (views.empty()) throw Error(ErrorKind::InvalidInput, "bake: no view has a photograph");
  for (const BakeView& v : views)
    if (!v.photo) throw Error(ErrorKind::InvalidInput, "bake: a view has no photograph");
  if (settings.size < 16 || settings.size > ctx_.device().limits().maxImageDimension2D)
    throw Error(ErrorKind::Limit, "bake: map size must be between 16 and the device's maximum image size");
  const VkDevice dev = ctx_.vkDevice();
  const uint32_t size = settings.size;
  BakeResult result;

  // 1. Visibility: depth maps on the GPU, then per-vertex weights.
  double depthMs = -1.0;
  const std::vector<DepthMap> depthMaps = renderDepthMaps(occluders, views, settings.depthMapSize, &depthMs);
  std::vector<ViewProjection> projections;
  for (const BakeView& v : views) projections.push_back(v.projection);
  result.weights = computeVertexWeights(surface, projections, depthMaps, settings.edgeFalloff, settings.depthBias);

  // 2. The unrolled mesh with, per pass, each vertex's coordinates and weights in that pass's views.
  std::vector<uint32_t> sources;
  const std::vector<CylinderVertex> unrolled = unrollOntoCylinder(surface, cylinder, &sources);
  const uint32_t passes = uint32_t((views.size() + kViewsPerPass - 1) / kViewsPerPass);
  std::vector<BakeVertex> vertices(unrolled.size() * passes);
  for (uint32_t p = 0; p < passes; ++p)
    for (size_t k = 0; k < unrolled.size(); ++k) {
      BakeVertex& bv = vertices[p * unrolled.size() + k];
      const uint32_t src = sources[k];
      bv = {};
      bv.cylinder = glm::vec4(unrolled[k].cylinder, result.weights.total[src]);
      for (uint32_t j = 0; j < kViewsPerPass; ++j) {
        const size_t vi = p * kViewsPerPass + j;
        if (vi >= views.size()) break;
        const glm::vec2 uv = projections[vi].textureCoordinate(unrolled[k].position);
        bv.uv[j / 2][(j % 2) * 2] = uv.x;
        bv.uv[j / 2][(j % 2) * 2 + 1] = uv.y;
        bv.weight[j / 4][j % 4] = result.weights.at(src, vi);
      }
    }
  const gpu::Buffer vertexBuffer =
      gpu::uploadBuffer(ctx_, std::as_bytes(std::span(vertices)), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);

  // Images: accumulation target, its depth, the push-pull pyramid (half size down to 1x1), the output.
  const gpu::GpuImage accum(ctx_.device(), {size, size, kAccumFormat,
                                            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                                            VK_FORMAT_R8G8B8A8_UNORM});  // raw sRGB bytes for the final pass
  const gpu::GpuImage depth(ctx_.device(), {size, size, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT});
  std::vector<gpu::GpuImage> levels;
  for (uint32_t s = std::max(1u, size / 2);; s = std::max(1u, s / 2)) {
    levels.emplace_back(ctx_.device(), gpu::ImageDesc{s, s, kLevelFormat,
                                                      VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT});
    if (s == 1) break;
  }
  const gpu::GpuImage output(ctx_.device(), {size, size, VK_FORMAT_R8G8B8A8_UNORM,
                                             VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
  const gpu::Buffer readback = gpu::createReadbackBuffer(ctx_.device(), output);

  // Descriptors.
  const uint32_t levelCount = uint32_t(levels.size());
  const gpu::DescriptorPool pool = gpu::createDescriptorPool(
      dev, passes + 2 * levelCount + 2,
      {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, passes * kViewsPerPass + levelCount + 4},
       {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 4 * levelCount + 4},
       {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1}});
  std::vector<VkDescriptorSet> photoSets;
  for (uint32_t p = 0; p < passes; ++p) {
    VkDescriptorSet set = gpu::allocateDescriptorSet(dev, pool.get(), photoLayout_.get());
    const uint32_t first = p * kViewsPerPass;
    const uint32_t count = std::min<uint32_t>(kViewsPerPass, uint32_t(views.size()) - first);
    for (uint32_t k = 0; k < kViewsPerPass; ++k)  // unused slots repeat a valid photo
      gpu::writeCombinedImageSampler(dev, set, 0, views[first + std::min(k, count - 1)].photo->view(), linear_.get(), k);
    photoSets.push_back(set);
  }
  auto storagePair = [&](const gpu::GpuImage& a, const gpu::GpuImage& b) {
    VkDescriptorSet set = gpu::allocateDescriptorSet(dev, pool.get(), twoImageLayout_.get());
    gpu::writeStorageImage(dev, set, 0, a.view());
    gpu::writeStorageImage(dev, set, 1, b.view());
    return set;
  };
  const VkDescriptorSet firstSet = gpu::allocateDescriptorSet(dev, pool.get(), firstLayout_.get());
  gpu::writeCombinedImageSampler(dev, firstSet, 0, accum.view(), linear_.get());
  gpu::writeStorageImage(dev, firstSet, 1, levels[0].view());
  std::vector<VkDescriptorSet> downSets, upSets;
  for (uint32_t k = 0; k + 1 < levelCount; ++k) {
    downSets.push_back(storagePair(levels[k], levels[k + 1]));
    VkDescriptorSet up = gpu::allocateDescriptorSet(dev, pool.get(), upLayout_.get());
    gpu::writeCombinedImageSampler(dev, up, 0, levels[k + 1].view(), linear_.get(), 0, VK_IMAGE_LAYOUT_GENERAL);
    gpu::writeStorageImage(dev, up, 1, levels[k].view());
    upSets.push_back(up);
  }
  const VkDescriptorSet finalSet = gpu::allocateDescriptorSet(dev, pool.get(), finalLayout_.get());
  gpu::writeCombinedImageSampler(dev, finalSet, 0, accum.alternateView(), linear_.get());
  gpu::writeCombinedImageSampler(dev, finalSet, 1, levels[0].view(), linear_.get(), 0, VK_IMAGE_LAYOUT_GENERAL);
  gpu::writeStorageImage(dev, finalSet, 2, output.view());
  gpu::writeBuffer(dev, finalSet, 3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, srgbTable_.get());

  gpu::TimestampPool timer(ctx_.device(), 8);
  ctx_.immediate([&](VkCommandBuffer cmd) {
    timer.reset(cmd);
    timer.write(cmd, 0, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
    const VkBuffer vb = vertexBuffer.get();
    const VkDeviceSize offset = 0;
    gpu::imageBarrier(cmd, depth.get(), VK_IMAGE_ASPECT_DEPTH_BIT, gpu::state::Undefined, gpu::state::DepthAttachment);
    beginDepthOnly(cmd, depth, VK_ATTACHMENT_LOAD_OP_CLEAR);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, bakePrepass_.get());
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
    vkCmdDraw(cmd, uint32_t(unrolled.size()), 1, 0, 0);
    vkCmdEndRendering(cmd);
    timer.write(cmd, 4, VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT);
    gpu::imageBarrier(cmd, accum.get(), VK_IMAGE_ASPECT_COLOR_BIT, gpu::state::Undefined, gpu::state::ColorAttachment);
    for (uint32_t p = 0; p < passes; ++p) {
      if (p > 0)
        gpu::imageBarrier(cmd, accum.get(), VK_IMAGE_ASPECT_COLOR_BIT, gpu::state::ColorAttachment,
                          gpu::state::ColorAttachment);
      gpu::imageBarrier(cmd, depth.get(), VK_IMAGE_ASPECT_DEPTH_BIT, gpu::state::DepthAttachment,
                        gpu::state::DepthAttachment);
      beginBlendPass(cmd, accum, depth, p == 0);
      const uint32_t count = std::min<uint32_t>(kViewsPerPass, uint32_t(views.size()) - p * kViewsPerPass);
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                        (p == 0 ? firstPass_ : laterPass_)[count - 1].get());
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, bakeLayout_.get(), 0, 1, &photoSets[p], 0, nullptr);
      vkCmdPushConstants(cmd, bakeLayout_.get(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(float), &settings.seenWeight);
      vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
      vkCmdDraw(cmd, uint32_t(unrolled.size()), 1, uint32_t(p * unrolled.size()), 0);
      vkCmdEndRendering(cmd);
    }
    timer.write(cmd, 1, VK_PIPELINE_STAGE_2_ALL_GRAPHICS_BIT);

    // 3. Fill what no view saw: push down to 1x1, pull back up, encode to 8-bit sRGB.
    gpu::imageBarrier(cmd, accum.get(), VK_IMAGE_ASPECT_COLOR_BIT, gpu::state::ColorAttachment,
                      gpu::state::ShaderRead);
    for (const gpu::GpuImage& level : levels)
      gpu::imageBarrier(cmd, level.get(), VK_IMAGE_ASPECT_COLOR_BIT, gpu::state::Undefined,
                        gpu::state::ComputeReadWrite);
    gpu::imageBarrier(cmd, output.get(), VK_IMAGE_ASPECT_COLOR_BIT, gpu::state::Undefined, gpu::state::ComputeReadWrite);
    auto dispatch = [&](VkPipeline pipeline, VkPipelineLayout layout, VkDescriptorSet set, uint32_t extent,
                        bool push) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
      if (push) vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(float), &settings.seenWeight);
      vkCmdDispatch(cmd, groups(extent), groups(extent), 1);
      gpu::computeToComputeBarrier(cmd);
    };
    dispatch(firstPipeline_.get(), firstPipelineLayout_.get(), firstSet, levels[0].desc().width, true);
    timer.write(cmd, 5, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    for (uint32_t k = 0; k + 1 < levelCount; ++k)
      dispatch(downPipeline_.get(), twoImagePipelineLayout_.get(), downSets[k], levels[k + 1].desc().width, true);
    for (uint32_t k = levelCount - 1; k-- > 0;)
      dispatch(upPipeline_.get(), upPipelineLayout_.get(), upSets[k], levels[k].desc().width, false);
    timer.write(cmd, 6, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    dispatch(finalPipeline_.get(), finalPipelineLayout_.get(), finalSet, size, true);
    timer.write(cmd, 2, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    gpu::recordReadback(cmd, output, gpu::state::ComputeReadWrite, readback);
    timer.write(cmd, 3, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT);
  });
  result.map = gpu::unpackImage8(readback, output);
  const auto blendMs = timer.elapsedMs(0, 3);
  if (blendMs && depthMs >= 0.0) result.gpuMs = *blendMs + depthMs;
  if (std::getenv("FACESTYLER_BAKE_TIMING"))
    std::fprintf(stderr,
                 "bake %u (GPU ms): depth maps %.1f, pre-pass %.1f, blend %.1f, fill %.1f (first %.1f, pyramid %.1f, "
                 "final %.1f), readback %.1f\n",
                 size, depthMs, timer.elapsedMs(0, 4).value_or(-1), timer.elapsedMs(4, 1).value_or(-1),
                 timer.elapsedMs(1, 2).value_or(-1), timer.elapsedMs(1, 5).value_or(-1), timer.elapsedMs(5, 6).value_or(-1),
                 timer.elapsedMs(6, 2).value_or(-1), timer.elapsedMs(2, 3).value_or(-1));
  return result;
}

}  // namespace facestyler
