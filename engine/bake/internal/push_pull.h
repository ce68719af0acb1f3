// Push-pull hole filling (Gortler et al.) on a small float image of (colour,
// confidence): push averages each 4x4 block by confidence down to 1x1, pull
// fills every texel that is not fully confident from the bilinear coarser
// level, back up to the top. Level 0 is the image being filled, in place.
#pragma once

#include "gpu/descriptors.h"
#include "gpu/gpu_image.h"
#include "gpu/pipeline.h"
#include "gpu/sampler.h"

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace facestyler {

struct PushPullPyramid {
  std::vector<gpu::GpuImage> levels;  // size, size / 4, ..., 1 (RGBA16F, storage + sampled)
  gpu::DescriptorPool pool;
  std::vector<VkDescriptorSet> push, pull;  // per level step k -> k + 1
};

class PushPull {
public:
  PushPull(VkDevice device, VkPipelineCache cache);

  // Level 0 is also a colour attachment, so a pre-bake can be drawn into it.
  PushPullPyramid makePyramid(const gpu::Device& device, uint32_t size, VkSampler linear) const;

  // Records the fill. Level 0 must be in ComputeReadWrite (GENERAL); all levels
  // stay there. Levels hold premultiplied (colour x confidence, confidence).
  // `prior` (linear colour), when given, stands for the coarsest level: what
  // nothing saw fades into it.
  void record(VkCommandBuffer cmd, const PushPullPyramid& pyramid, std::optional<glm::vec3> prior = {}) const;

private:
  gpu::DescriptorSetLayout pushSet_, pullSet_;
  gpu::PipelineLayout pushLayout_, pullLayout_;
  gpu::Pipeline push_, pull_;
};

}  // namespace facestyler
