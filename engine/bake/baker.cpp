#include "bake/baker.h"

#include "bake/internal/bake_geometry.h"
#include "bake/internal/bake_pipelines.h"
#include "bake/internal/push_pull.h"
#include "gpu/sampler.h"

#include "core/error.h"
#include "embedded_shaders.h"
#include "gpu/barrier.h"
#include "gpu/context.h"
#include "gpu/descriptors.h"
#include "gpu/query_pool.h"
#include "gpu/readback.h"
#include "gpu/upload.h"
#include "mesh/mesh_ops.h"
#include "gpu/gpu_mesh.h"
#include "gpu/render_pass.h"
#include "shader_abi.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <map>

namespace facestyler {

// What the bake keeps between bakes: its pipelines, the push-pull fill, and
// the images of the last map size.
struct Baker::Impl {
  explicit Impl(gpu::Context& ctx);
  struct Targets;  // the images of one map size, kept for the next bake of that size
  struct Run;      // one bake's geometry, descriptors and pipelines, and its recorded steps
  Targets& targetsFor(uint32_t size, bool accumulate);
  std::vector<DepthMap> renderDepthMaps(const TriangleMesh& occluders, std::span<const BakeView> views, uint32_t size,
                                        double* gpuMs);
  VertexWeights visibility(const TriangleMesh& surface, const TriangleMesh& occluders, std::span<const BakeView> views,
                           const BakeSettings& settings, double* gpuMs);
  BakeResult bake(const TriangleMesh& surface, const TriangleMesh& occluders, const CylinderProjection& cylinder,
                  std::span<const BakeView> views, const BakeSettings& settings, const VertexWeights* weights);

  gpu::Context& ctx_;
  gpu::Sampler linear_;
  gpu::PipelineLayout depthLayout_;
  gpu::Pipeline depthPipeline_;
  BakePipelines pipelines_;
  PushPull pushPull_;
  std::unique_ptr<Targets> targets_;
};

struct Baker::Impl::Targets {
  uint32_t size = 0;
  gpu::GpuImage map, depth;    // full size
  gpu::Buffer readback;        // of the map
  gpu::GpuImage accum;         // full-size float accumulation, for more views than one pass
  gpu::GpuImage prebakeDepth;  // pre-bake size
  PushPullPyramid pyramid;     // levels[0] is the pre-bake
};

namespace {

constexpr uint32_t kViewsPerPass = FS_BAKE_VIEWS_PER_PASS;

// Level 0 of the pyramid after the fill: sampled by the map's fragment shaders, still GENERAL.
constexpr gpu::ImageState kFilledRead{VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                      VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};

// The bake's passes: colour cleared to 0 (or not loaded where the draws write
// every texel), depth cleared to the far plane and kept only where it is read
// back, Vulkan's own viewport orientation (clip coordinates are texels).
gpu::Attachment attachment(const gpu::GpuImage& image, gpu::ImageState& state) {
  return {image.get(), image.view(), &state};
}
constexpr gpu::PassOptions kBakePass{.keepDepth = false, .imageViewport = true};

glm::vec3 boundsCenter(const Bounds& b) { return b.center(); }
float boundsRadius(const Bounds& b) { return 0.5f * glm::length(b.size()) * 1.05f + 1e-6f; }

}  // namespace

gpu::GpuImage uploadBakePhoto(gpu::Context& ctx, const Image8& photo) {
  return gpu::uploadTexture(ctx, photo, kBakePhotoFormat);
}

Baker::Impl::Impl(gpu::Context& ctx)
    : ctx_(ctx), pipelines_(ctx.vkDevice(), ctx.pipelineCache()), pushPull_(ctx.vkDevice(), ctx.pipelineCache()) {
  const VkDevice dev = ctx.vkDevice();
  linear_ = gpu::createLinearSampler(dev);
  depthLayout_ = gpu::createPipelineLayout(dev, {}, sizeof(shader_abi::DepthPush), VK_SHADER_STAGE_VERTEX_BIT);
  gpu::GraphicsPipelineDesc depth;
  depth.vertexSpirv = shaders::depth_vert;
  depth.fragmentSpirv = shaders::depth_frag;
  depth.layout = depthLayout_.get();
  depth.vertexBindings = gpu::GpuMesh::bindings();
  depth.vertexAttributes = {gpu::GpuMesh::attributes()[0]};
  depth.depthFormat = kVisibilityDepthFormat;
  depth.cache = ctx.pipelineCache();
  depthPipeline_ = gpu::createGraphicsPipeline(dev, depth);
}

Baker::Impl::Targets& Baker::Impl::targetsFor(uint32_t size, bool accumulate) {
  if (!targets_ || targets_->size != size) {
    const gpu::Device& device = ctx_.device();
    targets_.reset();  // free the old size's memory first
    auto t = std::make_unique<Targets>();
    t->size = size;
    t->map = gpu::GpuImage(
        device, {size, size, kBakeMapFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    t->depth = gpu::GpuImage(device, {size, size, kBakeDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT});
    t->readback = gpu::createReadbackBuffer(device, t->map);
    const uint32_t pre = std::max(4u, size / 8);
    t->prebakeDepth = gpu::GpuImage(device, {pre, pre, kBakeDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT});
    t->pyramid = pushPull_.makePyramid(device, pre, linear_.get());
    targets_ = std::move(t);
  }
  if (accumulate && !targets_->accum)
    targets_->accum = gpu::GpuImage(ctx_.device(), {size, size, kBakeAccumFormat,
                                                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT});
  return *targets_;
}

std::vector<DepthMap> Baker::Impl::renderDepthMaps(const TriangleMesh& occluders, std::span<const BakeView> views,
                                                   uint32_t size, double* gpuMs) {
  if (views.empty()) return {};
  const gpu::GpuMesh mesh(ctx_, occluders);
  const Bounds bounds = boundsOf(occluders);
  // All views side by side in one atlas: one pass and one copy, whatever the number of views.
  const uint32_t maxDim = ctx_.device().limits().maxImageDimension2D;
  if (size == 0 || size > maxDim) throw Error(ErrorKind::Limit, "bake: depth map size exceeds the device's image size");
  const auto count = uint32_t(views.size());
  const uint32_t columns = std::min(count, maxDim / size);
  const uint32_t rows = (count + columns - 1) / columns;
  const gpu::GpuImage atlas(ctx_.device(),
                            {size * columns, size * rows, kVisibilityDepthFormat,
                             VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
  const gpu::Buffer buffer = gpu::createReadbackBuffer(ctx_.device(), atlas);
  std::vector<DepthMap> maps(views.size());
  for (size_t i = 0; i < views.size(); ++i) {
    maps[i].size = size;
    maps[i].clipFromModel = views[i].projection.depthClipFromModel(boundsCenter(bounds), boundsRadius(bounds));
  }
  gpu::TimestampPool timer(ctx_.device(), 2);
  ctx_.immediate([&](VkCommandBuffer cmd) {
    timer.reset(cmd);
    timer.write(cmd, 0, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
    gpu::ImageState atlasState = gpu::state::Undefined;
    gpu::PassOptions keep = kBakePass;
    keep.keepDepth = true;
    gpu::beginPass(cmd, atlas.extent(), {}, attachment(atlas, atlasState), keep);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, depthPipeline_.get());
    for (uint32_t i = 0; i < count; ++i) {
      const VkOffset2D at{int32_t((i % columns) * size), int32_t((i / columns) * size)};
      const VkViewport viewport{float(at.x), float(at.y), float(size), float(size), 0.0f, 1.0f};
      const VkRect2D scissor{at, {size, size}};
      vkCmdSetViewport(cmd, 0, 1, &viewport);
      vkCmdSetScissor(cmd, 0, 1, &scissor);
      const shader_abi::DepthPush push{maps[i].clipFromModel};
      vkCmdPushConstants(cmd, depthLayout_.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
      mesh.draw(cmd);
    }
    vkCmdEndRendering(cmd);
    gpu::recordReadback(cmd, atlas, gpu::state::DepthAttachment, buffer);
    timer.write(cmd, 1, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT);
  });
  const std::vector<float> all = gpu::unpackFloats(buffer, atlas);
  const size_t pitch = size_t(size) * columns;
  for (uint32_t i = 0; i < count; ++i) {
    maps[i].depth.resize(size_t(size) * size);
    const size_t x0 = size_t(i % columns) * size, y0 = size_t(i / columns) * size;
    for (size_t y = 0; y < size; ++y)
      std::copy_n(all.begin() + std::ptrdiff_t((y0 + y) * pitch + x0), size,
                  maps[i].depth.begin() + std::ptrdiff_t(y * size));
  }
  if (gpuMs) *gpuMs = timer.elapsedMs(0, 1).value_or(-1.0);
  return maps;
}

namespace {

void checkBakeInputs(std::span<const BakeView> views, const BakeSettings& settings, uint32_t maxImageSize) {
  if (views.empty()) throw Error(ErrorKind::InvalidInput, "bake: no view has a photograph");
  for (const BakeView& v : views) {
    if (!v.photo) throw Error(ErrorKind::InvalidInput, "bake: a view has no photograph");
    if (v.photo->desc().format != kBakePhotoFormat)
      throw Error(ErrorKind::InvalidInput, "bake: photographs must be uploaded with uploadBakePhoto (RGBA8 UNORM)");
  }
  if (settings.size < 16 || settings.size > maxImageSize)
    throw Error(ErrorKind::Limit, "bake: map size must be between 16 and the device's maximum image size");
  if (!(settings.seenWeight > 0.0f)) throw Error(ErrorKind::InvalidInput, "bake: seenWeight must be positive");
}

// A buffer the GPU reads once, straight from host memory.
gpu::Buffer hostBuffer(const gpu::Device& device, std::span<const std::byte> bytes, VkBufferUsageFlags usage) {
  gpu::Buffer b(device, std::max<size_t>(bytes.size(), 1), usage, gpu::MemoryUsage::Upload);
  b.write(bytes);
  return b;
}

}  // namespace

// One bake after visibility: the unrolled mesh on the GPU, the descriptors of
// the photographs (each pass of all views, each draw's views) and of the
// filled pre-bake and the accumulation, the pipelines, and the recorded steps.
struct Baker::Impl::Run {
  Run(Impl& baker, std::span<const BakeView> views, const BakeSettings& settings, const BakeGeometry& geometry);

  // The pre-bake at an eighth of the size, its holes filled by push-pull.
  void recordPrebake(VkCommandBuffer cmd) const;
  // The map: each view group drawn with its own photographs, or resolved from
  // the accumulation of all views; every texel written.
  void recordMap(VkCommandBuffer cmd) const;

  const Impl& baker;
  std::span<const BakeView> views;
  const BakeSettings& settings;
  const BakeGeometry& geometry;
  const uint32_t passes;
  const bool onePass;
  Targets& t;
  gpu::Buffer vertexBuffer, indexBuffer;
  gpu::DescriptorPool pool;
  std::vector<std::vector<uint32_t>> passViews;
  std::vector<VkDescriptorSet> passSets;
  std::map<std::vector<uint32_t>, VkDescriptorSet> drawSets;
  std::vector<gpu::Buffer> lightBuffers;  // one per photo set: its views' lights in slot order
  VkDescriptorSet fillSet = VK_NULL_HANDLE;
  std::vector<VkPipeline> accumulate, drawPipelines;
  VkPipeline finish = VK_NULL_HANDLE;

private:
  VkDescriptorSet photoSet(std::span<const uint32_t> ids);
  void push(VkCommandBuffer cmd, uint32_t targetSize) const;
  void bindGeometry(VkCommandBuffer cmd) const;
  void bindPhotos(VkCommandBuffer cmd, VkDescriptorSet set) const;
  // Every pass of all views into a float target (the pre-bake, or the map's accumulation).
  void accumulateInto(VkCommandBuffer cmd, const gpu::GpuImage& target, const gpu::GpuImage& depth) const;
};

Baker::Impl::Run::Run(Impl& b, std::span<const BakeView> v, const BakeSettings& s, const BakeGeometry& g)
    : baker(b),
      views(v),
      settings(s),
      geometry(g),
      passes(uint32_t((v.size() + kViewsPerPass - 1) / kViewsPerPass)),
      onePass(g.onePass),
      t(b.targetsFor(s.size, !g.onePass)),
      vertexBuffer(
          hostBuffer(b.ctx_.device(), std::as_bytes(std::span(g.vertices)), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT)),
      indexBuffer(hostBuffer(b.ctx_.device(), std::as_bytes(std::span(g.indices)), VK_BUFFER_USAGE_INDEX_BUFFER_BIT)) {
  const VkDevice dev = b.ctx_.vkDevice();
  const gpu::GpuImage& prebake = t.pyramid.levels.front();
  pool = gpu::createDescriptorPool(
      dev, passes + uint32_t(g.draws.size()) + 1,
      {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, (passes + uint32_t(g.draws.size())) * kViewsPerPass + 2},
       {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, passes + uint32_t(g.draws.size())}});
  lightBuffers.reserve(passes + g.draws.size());
  passViews.resize(passes);
  for (uint32_t p = 0; p < passes; ++p) {
    for (uint32_t i = p * kViewsPerPass; i < std::min<size_t>(v.size(), (p + 1) * kViewsPerPass); ++i)
      passViews[p].push_back(i);
    passSets.push_back(photoSet(passViews[p]));
  }
  for (const BakeDraw& d : g.draws)
    if (!drawSets.count(d.views)) drawSets[d.views] = photoSet(d.views);
  fillSet = gpu::allocateDescriptorSet(dev, pool.get(), b.pipelines_.fillSetLayout());
  gpu::writeCombinedImageSampler(dev, fillSet, 0, prebake.view(), b.linear_.get(), 0, VK_IMAGE_LAYOUT_GENERAL);
  if (!onePass) gpu::writeCombinedImageSampler(dev, fillSet, 1, t.accum.view(), b.linear_.get());
  else  // not read by the one-pass shaders, but every binding holds a valid image
    gpu::writeCombinedImageSampler(dev, fillSet, 1, prebake.view(), b.linear_.get(), 0, VK_IMAGE_LAYOUT_GENERAL);
  // Pipelines (built on first use, then kept).
  for (uint32_t p = 0; p < passes; ++p)
    accumulate.push_back(b.pipelines_.accumulate(uint32_t(passViews[p].size()), p == 0));
  for (const BakeDraw& d : g.draws) drawPipelines.push_back(b.pipelines_.map(uint32_t(d.views.size()), d.fill));
  finish = onePass ? b.pipelines_.fillUncovered() : b.pipelines_.resolve();
}

VkDescriptorSet Baker::Impl::Run::photoSet(std::span<const uint32_t> ids) {
  const VkDevice dev = baker.ctx_.vkDevice();
  VkDescriptorSet set = gpu::allocateDescriptorSet(dev, pool.get(), baker.pipelines_.photoSetLayout());
  shader_abi::BakeLights lights{};
  for (uint32_t k = 0; k < kViewsPerPass; ++k) {  // unused slots repeat a valid photo
    const BakeView& v = views[ids.empty() ? 0 : ids[std::min<size_t>(k, ids.size() - 1)]];
    gpu::writeCombinedImageSampler(dev, set, 0, v.photo->view(), baker.linear_.get(), k);
    for (size_t c = 0; c < 9; ++c) lights.view[k].sh[c] = glm::vec4(v.light.c[c], 0.0f);
    lights.view[k].cap = glm::vec4(v.albedoCap, v.shadingFloor);
    lights.view[k].flags = glm::vec4(v.useMask ? 1.0f : 0.0f, 0.0f, 0.0f, 0.0f);
  }
  lightBuffers.push_back(
      hostBuffer(baker.ctx_.device(), std::as_bytes(std::span(&lights, 1)), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT));
  gpu::writeBuffer(dev, set, 1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, lightBuffers.back().get());
  return set;
}

void Baker::Impl::Run::push(VkCommandBuffer cmd, uint32_t targetSize) const {
  const shader_abi::BakePush values{settings.seenWeight, 1.0f / float(targetSize)};
  vkCmdPushConstants(cmd, baker.pipelines_.layout(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(values), &values);
}

void Baker::Impl::Run::bindGeometry(VkCommandBuffer cmd) const {
  const VkBuffer vb = vertexBuffer.get();
  const VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
  vkCmdBindIndexBuffer(cmd, indexBuffer.get(), 0, VK_INDEX_TYPE_UINT32);
}

void Baker::Impl::Run::bindPhotos(VkCommandBuffer cmd, VkDescriptorSet set) const {
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, baker.pipelines_.layout(), 0, 1, &set, 0, nullptr);
}

void Baker::Impl::Run::accumulateInto(VkCommandBuffer cmd, const gpu::GpuImage& target,
                                      const gpu::GpuImage& depth) const {
  gpu::ImageState targetState = gpu::state::Undefined, depthState = gpu::state::Undefined;
  gpu::beginPass(cmd, target.extent(), attachment(target, targetState), attachment(depth, depthState), kBakePass);
  push(cmd, target.desc().width);
  bindGeometry(cmd);
  for (uint32_t p = 0; p < passes; ++p) {  // later passes add to the first in draw order: no barrier
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, accumulate[p]);
    bindPhotos(cmd, passSets[p]);
    vkCmdDrawIndexed(cmd, geometry.allIndexCount, 1, 0, int32_t(p * geometry.allPassVertices), 0);
  }
  vkCmdEndRendering(cmd);
}

void Baker::Impl::Run::recordPrebake(VkCommandBuffer cmd) const {
  const gpu::GpuImage& prebake = t.pyramid.levels.front();
  accumulateInto(cmd, prebake, t.prebakeDepth);
  gpu::imageBarrier(cmd, prebake.get(), VK_IMAGE_ASPECT_COLOR_BIT, gpu::state::ColorAttachment,
                    gpu::state::ComputeReadWrite);
  std::optional<glm::vec3> prior;
  if (settings.fillColour) prior = *settings.fillColour * *settings.fillColour;  // gamma 2, as the blend
  baker.pushPull_.record(cmd, t.pyramid, prior);
  gpu::imageBarrier(cmd, prebake.get(), VK_IMAGE_ASPECT_COLOR_BIT, gpu::state::ComputeReadWrite, kFilledRead);
}

void Baker::Impl::Run::recordMap(VkCommandBuffer cmd) const {
  const uint32_t size = settings.size;
  if (!onePass) {
    accumulateInto(cmd, t.accum, t.depth);
    gpu::imageBarrier(cmd, t.accum.get(), VK_IMAGE_ASPECT_COLOR_BIT, gpu::state::ColorAttachment,
                      gpu::state::FragmentRead);
  }
  // Every texel is written: by its outermost triangle, or by the fill (resolve) at the far plane.
  gpu::ImageState mapState = gpu::state::Undefined, depthState = gpu::state::Undefined;
  gpu::PassOptions overwritten = kBakePass;
  overwritten.colour = gpu::PassOptions::Colour::Overwritten;
  gpu::beginPass(cmd, t.map.extent(), attachment(t.map, mapState),
                 onePass ? attachment(t.depth, depthState) : gpu::Attachment{}, overwritten);
  push(cmd, size);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, baker.pipelines_.layout(), 1, 1, &fillSet, 0, nullptr);
  if (onePass) {
    bindGeometry(cmd);
    for (size_t i = 0; i < geometry.draws.size(); ++i) {
      const BakeDraw& d = geometry.draws[i];
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, drawPipelines[i]);
      bindPhotos(cmd, drawSets.at(d.views));
      vkCmdDrawIndexed(cmd, d.indexCount, 1, d.firstIndex, d.vertexOffset, 0);
    }
    // Texels no triangle covers kept the cleared far depth: the fill is drawn there only.
    const VkViewport far{0.0f, 0.0f, float(size), float(size), 1.0f, 1.0f};
    vkCmdSetViewport(cmd, 0, 1, &far);
  }
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, finish);
  vkCmdDraw(cmd, 3, 1, 0, 0);
  vkCmdEndRendering(cmd);
}

VertexWeights Baker::Impl::visibility(const TriangleMesh& surface, const TriangleMesh& occluders,
                                      std::span<const BakeView> views, const BakeSettings& settings, double* gpuMs) {
  checkBakeInputs(views, settings, ctx_.device().limits().maxImageDimension2D);
  const std::vector<DepthMap> depthMaps = renderDepthMaps(occluders, views, settings.depthMapSize, gpuMs);
  std::vector<ViewProjection> projections;
  for (const BakeView& v : views) projections.push_back(v.projection);
  return computeVertexWeights(surface, projections, depthMaps, settings.edgeFalloff, settings.depthBias);
}

BakeResult Baker::Impl::bake(const TriangleMesh& surface, const TriangleMesh& occluders,
                             const CylinderProjection& cylinder, std::span<const BakeView> views,
                             const BakeSettings& settings, const VertexWeights* weights) {
  checkBakeInputs(views, settings, ctx_.device().limits().maxImageDimension2D);
  if (weights && (weights->views != views.size() || weights->total.size() != surface.vertices.size()))
    throw Error(ErrorKind::InvalidInput, "bake: the weights given are not the surface's in these views");
  BakeResult result;
  // 1. Visibility: depth maps on the GPU, then per-vertex weights (unless given).
  double depthMs = weights ? 0.0 : -1.0;
  result.weights = weights ? *weights : visibility(surface, occluders, views, settings, &depthMs);
  std::vector<ViewProjection> projections;
  for (const BakeView& v : views) projections.push_back(v.projection);
  // 2. The unrolled mesh, each triangle with the views that weigh on it.
  const bool masked = std::any_of(views.begin(), views.end(), [](const BakeView& v) { return v.masked; });
  const BakeGeometry geometry =
      buildBakeGeometry(surface, cylinder, projections, result.weights, settings.seenWeight, masked);
  // 3. Its buffers, descriptors and pipelines; 4 and 5 recorded in one submission.
  const Run run(*this, views, settings, geometry);
  result.accumulationPasses = run.onePass ? 0 : run.passes;
  gpu::TimestampPool timer(ctx_.device(), 3);
  ctx_.immediate([&](VkCommandBuffer cmd) {
    timer.reset(cmd);
    timer.write(cmd, 0, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
    run.recordPrebake(cmd);
    run.recordMap(cmd);
    timer.write(cmd, 1, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT);
    gpu::recordReadback(cmd, run.t.map, gpu::state::ColorAttachment, run.t.readback);
    timer.write(cmd, 2, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT);
  });
  result.map = gpu::unpackImage8(run.t.readback, run.t.map);
  const auto mapMs = timer.elapsedMs(0, 2);
  if (mapMs && depthMs >= 0.0) result.gpuMs = *mapMs + depthMs;
  if (std::getenv("FACESTYLER_BAKE_TIMING"))
    std::fprintf(stderr, "bake %u (GPU ms): depth maps %.1f, pre-bake + map %.1f, readback %.1f\n", settings.size,
                 depthMs, timer.elapsedMs(0, 1).value_or(-1), timer.elapsedMs(1, 2).value_or(-1));
  return result;
}

Baker::Baker(gpu::Context& ctx) : impl_(std::make_unique<Impl>(ctx)) {}
Baker::~Baker() = default;

std::vector<DepthMap> Baker::renderDepthMaps(const TriangleMesh& occluders, std::span<const BakeView> views,
                                             uint32_t size, double* gpuMs) {
  return impl_->renderDepthMaps(occluders, views, size, gpuMs);
}

VertexWeights Baker::visibility(const TriangleMesh& surface, const TriangleMesh& occluders,
                                std::span<const BakeView> views, const BakeSettings& settings, double* gpuMs) {
  return impl_->visibility(surface, occluders, views, settings, gpuMs);
}

BakeResult Baker::bake(const TriangleMesh& surface, const TriangleMesh& occluders, const CylinderProjection& cylinder,
                       std::span<const BakeView> views, const BakeSettings& settings, const VertexWeights* weights) {
  return impl_->bake(surface, occluders, cylinder, views, settings, weights);
}

}  // namespace facestyler
