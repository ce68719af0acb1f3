// The bake's descriptor layouts and graphics pipelines. A pipeline is built
// the first time a bake needs it: each specialisation (views in the pass,
// fill or not) costs lavapipe tens of milliseconds to compile, and a bake
// uses only a few of them.
#pragma once

#include "gpu/descriptors.h"
#include "gpu/pipeline.h"

#include <cstdint>
#include <map>

namespace facestyler {

// Formats: the map holds encoded colour (raw sRGB-style bytes, alpha = seen);
// blending happens in linear light in float targets.
inline constexpr VkFormat kBakeMapFormat = VK_FORMAT_R8G8B8A8_UNORM;
inline constexpr VkFormat kBakeAccumFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
inline constexpr VkFormat kBakeDepthFormat = VK_FORMAT_D32_SFLOAT;        // cylinder depth of the map
inline constexpr VkFormat kVisibilityDepthFormat = VK_FORMAT_D32_SFLOAT;  // per-view depth maps, read back
inline constexpr VkFormat kBakePhotoFormat = VK_FORMAT_R8G8B8A8_UNORM;

// One vertex of the unrolled mesh as bake.vert reads it.
struct BakeVertex {
  float cylinder[4];  // u, v, depth, coverage (total raw weight)
  float uv[4][4];     // texture coordinate in the pass's views, two per vec4
  float weight[2][4];
  float normal[4];  // model space (the views' lights are divided out at it), w unused
};
static_assert(sizeof(BakeVertex) == 128);

class BakePipelines {
public:
  BakePipelines(VkDevice device, VkPipelineCache cache);

  // Set 0: the pass's photographs and their lights (BakeLights). Set 1: the
  // filled pre-bake and the float accumulation.
  VkDescriptorSetLayout photoSetLayout() const { return photoSet_.get(); }
  VkDescriptorSetLayout fillSetLayout() const { return fillSet_.get(); }
  VkPipelineLayout layout() const { return layout_.get(); }  // both sets, BakePush

  VkPipeline accumulate(uint32_t views, bool first);  // float target; later passes add
  VkPipeline map(uint32_t views, bool fill);          // map target (views 0: the fill alone)
  VkPipeline fillUncovered();                         // map + depth: far-plane texels take the fill
  VkPipeline resolve();                               // map only: float accumulation -> map

private:
  enum class Kind : uint32_t { AccumulateFirst, AccumulateLater, Map, MapFill, Fill, Resolve };
  VkPipeline cached(Kind kind, uint32_t views);
  gpu::Pipeline build(Kind kind, uint32_t views) const;

  VkDevice device_;
  VkPipelineCache cache_;
  gpu::DescriptorSetLayout photoSet_, fillSet_;
  gpu::PipelineLayout layout_;
  std::map<uint32_t, gpu::Pipeline> pipelines_;
};

}  // namespace facestyler
