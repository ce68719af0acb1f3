// The textured, lit mesh pipeline (shaders/mesh.vert + mesh.frag): one
// combined image sampler at set 0 binding 0, shader_abi::MeshPush as push constants.
#pragma once

#include "gpu/descriptors.h"
#include "gpu/pipeline.h"
#include "shader_abi.h"

namespace facestyler::gpu {
class Context;
}

namespace facestyler {

struct MeshPipelineOptions {
  VkFormat colorFormat = VK_FORMAT_R8G8B8A8_SRGB;
  VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
  VkCullModeFlags cullMode = VK_CULL_MODE_BACK_BIT;
  gpu::Blend blend = gpu::Blend::None;
  bool depthWrite = true;
  uint32_t maxTextures = 16;  // descriptor sets this pipeline can hand out
};

class MeshPipeline {
public:
  MeshPipeline(gpu::Context& ctx, const MeshPipelineOptions& options = {});

  // A descriptor set binding `view` with `sampler`; lives as long as the pipeline.
  VkDescriptorSet textureSet(VkImageView view, VkSampler sampler);

  void bind(VkCommandBuffer cmd, VkDescriptorSet texture) const;
  void push(VkCommandBuffer cmd, const shader_abi::MeshPush& constants) const;

private:
  VkDevice device_;
  gpu::DescriptorSetLayout setLayout_;
  gpu::DescriptorPool pool_;
  gpu::PipelineLayout layout_;
  gpu::Pipeline pipeline_;
};

}  // namespace facestyler
