// Pipeline layouts and graphics/compute pipelines built from embedded SPIR-V.
// Graphics pipelines use dynamic rendering (no render passes) and dynamic
// viewport/scissor.
#pragma once

#include "gpu/device_handle.h"

#include <cstdint>
#include <span>
#include <vector>

namespace facestyler::gpu {

using PipelineLayout = DeviceHandle<VkPipelineLayout, vkDestroyPipelineLayout>;
using Pipeline = DeviceHandle<VkPipeline, vkDestroyPipeline>;

PipelineLayout createPipelineLayout(VkDevice device, std::span<const VkDescriptorSetLayout> setLayouts,
                                    uint32_t pushConstantBytes,
                                    VkShaderStageFlags pushStages = VK_SHADER_STAGE_VERTEX_BIT |
                                                                    VK_SHADER_STAGE_FRAGMENT_BIT);

enum class Blend { None, Alpha, Additive };

struct GraphicsPipelineDesc {
  std::span<const uint32_t> vertexSpirv;
  std::span<const uint32_t> fragmentSpirv;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  std::vector<VkVertexInputBindingDescription> vertexBindings;
  std::vector<VkVertexInputAttributeDescription> vertexAttributes;
  std::vector<VkFormat> colorFormats;
  VkFormat depthFormat = VK_FORMAT_UNDEFINED;
  bool depthTest = true;
  bool depthWrite = true;
  VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
  VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
  VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  Blend blend = Blend::None;
  std::vector<int32_t> fragmentConstants;  // specialization constants 0, 1, ... of the fragment shader
  VkPipelineCache cache = VK_NULL_HANDLE;   // the context's (gpu::Context::pipelineCache)
};

Pipeline createGraphicsPipeline(VkDevice device, const GraphicsPipelineDesc& desc);
Pipeline createComputePipeline(VkDevice device, VkPipelineLayout layout, std::span<const uint32_t> spirv,
                               VkPipelineCache cache = VK_NULL_HANDLE);

}  // namespace facestyler::gpu
