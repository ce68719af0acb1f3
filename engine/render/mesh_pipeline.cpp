#include "render/mesh_pipeline.h"

#include "embedded_shaders.h"
#include "gpu/context.h"
#include "gpu/gpu_mesh.h"

namespace facestyler {

MeshPipeline::MeshPipeline(gpu::Context& ctx, const MeshPipelineOptions& options) : device_(ctx.vkDevice()) {
  setLayout_ = gpu::createDescriptorSetLayout(
      device_, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}});
  pool_ = gpu::createDescriptorPool(device_, options.maxTextures,
                                    {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, options.maxTextures}});
  const VkDescriptorSetLayout sets[] = {setLayout_.get()};
  layout_ = gpu::createPipelineLayout(device_, sets, sizeof(shader_abi::MeshPush));
  gpu::GraphicsPipelineDesc desc;
  desc.vertexSpirv = shaders::mesh_vert;
  desc.fragmentSpirv = shaders::mesh_frag;
  desc.layout = layout_.get();
  desc.vertexBindings = gpu::GpuMesh::bindings();
  desc.vertexAttributes = gpu::GpuMesh::attributes();
  desc.colorFormats = {options.colorFormat};
  desc.depthFormat = options.depthFormat;
  desc.depthWrite = options.depthWrite;
  desc.cullMode = options.cullMode;
  desc.blend = options.blend;
  desc.cache = ctx.pipelineCache();
  pipeline_ = gpu::createGraphicsPipeline(device_, desc);
}

VkDescriptorSet MeshPipeline::textureSet(VkImageView view, VkSampler sampler) {
  VkDescriptorSet set = gpu::allocateDescriptorSet(device_, pool_.get(), setLayout_.get());
  gpu::writeCombinedImageSampler(device_, set, 0, view, sampler);
  return set;
}

void MeshPipeline::bind(VkCommandBuffer cmd, VkDescriptorSet texture) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &texture, 0, nullptr);
}

void MeshPipeline::push(VkCommandBuffer cmd, const shader_abi::MeshPush& constants) const {
  vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                     sizeof(constants), &constants);
}

}  // namespace facestyler
