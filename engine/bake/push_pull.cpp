#include "bake/internal/push_pull.h"

#include "bake/internal/bake_pipelines.h"
#include "embedded_shaders.h"
#include "gpu/barrier.h"
#include "gpu/device.h"
#include "shader_abi.h"

#include <algorithm>

namespace facestyler {
namespace {
uint32_t groups(uint32_t n) { return (n + 7) / 8; }
}  // namespace

PushPull::PushPull(VkDevice device, VkPipelineCache cache) {
  pushSet_ =
      gpu::createDescriptorSetLayout(device, {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
                                              {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}});
  pullSet_ = gpu::createDescriptorSetLayout(
      device, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
               {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}});
  const VkDescriptorSetLayout push[] = {pushSet_.get()};
  const VkDescriptorSetLayout pull[] = {pullSet_.get()};
  pushLayout_ = gpu::createPipelineLayout(device, push, 0);
  pullLayout_ = gpu::createPipelineLayout(device, pull, sizeof(shader_abi::PushPullPush), VK_SHADER_STAGE_COMPUTE_BIT);
  push_ = gpu::createComputePipeline(device, pushLayout_.get(), shaders::pushpull_down_comp, cache);
  pull_ = gpu::createComputePipeline(device, pullLayout_.get(), shaders::pushpull_up_comp, cache);
}

PushPullPyramid PushPull::makePyramid(const gpu::Device& device, uint32_t size, VkSampler linear) const {
  PushPullPyramid p;
  for (uint32_t s = size;; s = std::max(1u, s / FS_PUSHPULL_FACTOR)) {
    VkImageUsageFlags usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    if (p.levels.empty()) usage |= VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    p.levels.emplace_back(device, gpu::ImageDesc{s, s, kBakeAccumFormat, usage});
    if (s == 1) break;
  }
  const auto steps = uint32_t(p.levels.size() - 1);
  const VkDevice dev = device.get();
  p.pool = gpu::createDescriptorPool(
      dev, 2 * steps + 1,
      {{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 3 * steps + 1}, {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, steps + 1}});
  for (uint32_t k = 0; k < steps; ++k) {
    VkDescriptorSet push = gpu::allocateDescriptorSet(dev, p.pool.get(), pushSet_.get());
    gpu::writeStorageImage(dev, push, 0, p.levels[k].view());
    gpu::writeStorageImage(dev, push, 1, p.levels[k + 1].view());
    p.push.push_back(push);
    VkDescriptorSet pull = gpu::allocateDescriptorSet(dev, p.pool.get(), pullSet_.get());
    gpu::writeCombinedImageSampler(dev, pull, 0, p.levels[k + 1].view(), linear, 0, VK_IMAGE_LAYOUT_GENERAL);
    gpu::writeStorageImage(dev, pull, 1, p.levels[k].view());
    p.pull.push_back(pull);
  }
  return p;
}

void PushPull::record(VkCommandBuffer cmd, const PushPullPyramid& p, std::optional<glm::vec3> prior) const {
  for (size_t k = 1; k < p.levels.size(); ++k)
    gpu::imageBarrier(cmd, p.levels[k].get(), VK_IMAGE_ASPECT_COLOR_BIT, gpu::state::Undefined,
                      gpu::state::ComputeReadWrite);
  auto dispatch = [&](VkPipeline pipeline, VkPipelineLayout layout, VkDescriptorSet set, uint32_t extent) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
    vkCmdDispatch(cmd, groups(extent), groups(extent), 1);
    gpu::computeToComputeBarrier(cmd);
  };
  const auto steps = uint32_t(p.push.size());
  for (uint32_t k = 0; k < steps; ++k)
    dispatch(push_.get(), pushLayout_.get(), p.push[k], p.levels[k + 1].desc().width);
  for (uint32_t k = steps; k-- > 0;) {
    const shader_abi::PushPullPush values{
        glm::vec4(prior.value_or(glm::vec3(0.0f)), prior && k + 1 == steps ? 1.0f : 0.0f)};
    vkCmdPushConstants(cmd, pullLayout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(values), &values);
    dispatch(pull_.get(), pullLayout_.get(), p.pull[k], p.levels[k].desc().width);
  }
}

}  // namespace facestyler
