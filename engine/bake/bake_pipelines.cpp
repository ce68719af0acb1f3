#include "bake/internal/bake_pipelines.h"

#include "embedded_shaders.h"
#include "shader_abi.h"

#include <cstddef>

namespace facestyler {

BakePipelines::BakePipelines(VkDevice device, VkPipelineCache cache) : device_(device), cache_(cache) {
  photoSet_ = gpu::createDescriptorSetLayout(
      device, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT, FS_BAKE_VIEWS_PER_PASS},
               {1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT}});
  fillSet_ = gpu::createDescriptorSetLayout(
      device, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
               {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}});
  const VkDescriptorSetLayout sets[] = {photoSet_.get(), fillSet_.get()};
  layout_ = gpu::createPipelineLayout(device, sets, sizeof(shader_abi::BakePush), VK_SHADER_STAGE_FRAGMENT_BIT);
}

VkPipeline BakePipelines::accumulate(uint32_t views, bool first) {
  return cached(first ? Kind::AccumulateFirst : Kind::AccumulateLater, views);
}
VkPipeline BakePipelines::map(uint32_t views, bool fill) { return cached(fill ? Kind::MapFill : Kind::Map, views); }
VkPipeline BakePipelines::fillUncovered() { return cached(Kind::Fill, 0); }
VkPipeline BakePipelines::resolve() { return cached(Kind::Resolve, 0); }

VkPipeline BakePipelines::cached(Kind kind, uint32_t views) {
  const uint32_t key = uint32_t(kind) * 64 + views;
  auto it = pipelines_.find(key);
  if (it == pipelines_.end()) it = pipelines_.emplace(key, build(kind, views)).first;
  return it->second.get();
}

gpu::Pipeline BakePipelines::build(Kind kind, uint32_t views) const {
  gpu::GraphicsPipelineDesc d;
  d.layout = layout_.get();
  d.depthFormat = kBakeDepthFormat;
  // The outermost surface of each texel wins (the geometry comes nearest first,
  // so the layers behind are rejected before shading).
  d.depthCompare = VK_COMPARE_OP_LESS;
  if (kind == Kind::Fill || kind == Kind::Resolve) {
    d.vertexSpirv = shaders::fullscreen_vert;
    d.fragmentSpirv = shaders::bake_fill_frag;
    d.colorFormats = {kBakeMapFormat};
    d.fragmentConstants = {kind == Kind::Resolve ? 1 : 0};
    d.depthCompare = VK_COMPARE_OP_EQUAL;  // drawn at the far plane: the texels nothing covered
    d.depthWrite = false;
    if (kind == Kind::Resolve) d.depthFormat = VK_FORMAT_UNDEFINED;  // every texel
    d.cache = cache_;
    d.cache = cache_;
    return gpu::createGraphicsPipeline(device_, d);
  }
  d.vertexSpirv = shaders::bake_vert;
  d.vertexBindings = {{0, sizeof(BakeVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  d.vertexAttributes.push_back({0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(BakeVertex, cylinder))});
  for (uint32_t i = 0; i < 4; ++i)
    d.vertexAttributes.push_back(
        {1 + i, 0, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(BakeVertex, uv) + i * 4 * sizeof(float))});
  for (uint32_t i = 0; i < 2; ++i)
    d.vertexAttributes.push_back(
        {5 + i, 0, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(BakeVertex, weight) + i * 4 * sizeof(float))});
  d.vertexAttributes.push_back({7, 0, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(BakeVertex, normal))});
  switch (kind) {
    case Kind::AccumulateFirst:
    case Kind::AccumulateLater:
      d.fragmentSpirv = shaders::bake_accumulate_frag;
      d.colorFormats = {kBakeAccumFormat};
      d.fragmentConstants = {int32_t(views)};
      // The first pass writes the outermost surface; later passes of 8 views add
      // to exactly that surface.
      if (kind == Kind::AccumulateLater) {
        d.blend = gpu::Blend::Additive;
        d.depthCompare = VK_COMPARE_OP_EQUAL;
        d.depthWrite = false;
      }
      break;
    default:
      d.fragmentSpirv = shaders::bake_map_frag;
      d.colorFormats = {kBakeMapFormat};
      d.fragmentConstants = {int32_t(views), kind == Kind::MapFill ? 1 : 0};
      break;
  }
  d.cache = cache_;
  return gpu::createGraphicsPipeline(device_, d);
}

}  // namespace facestyler
