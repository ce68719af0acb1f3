#include "render/environment.h"

#include "shader_abi.h"

#include "core/error.h"
#include "embedded_shaders.h"
#include "gpu/barrier.h"
#include "gpu/context.h"
#include "gpu/upload.h"
#include "image/image_io.h"
#include "image/resample.h"
#include "gpu/render_pass.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace facestyler {

Environment::Environment(gpu::Context& ctx, VkFormat colorFormat, VkFormat /*depthFormat*/)
    : ctx_(ctx), colorFormat_(colorFormat) {
  const VkDevice dev = ctx.vkDevice();
  linear_ = gpu::createLinearSampler(dev);
  sampleLayout_ = gpu::createDescriptorSetLayout(
      dev, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}});
  fitLayout_ =
      gpu::createDescriptorSetLayout(dev, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
                                           {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}});
  blurLayout_ =
      gpu::createDescriptorSetLayout(dev, {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
                                           {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}});
  const VkDescriptorSetLayout s[] = {sampleLayout_.get()}, f[] = {fitLayout_.get()}, b[] = {blurLayout_.get()};
  drawLayout_ = gpu::createPipelineLayout(dev, s, 0);
  fitPipelineLayout_ = gpu::createPipelineLayout(dev, f, sizeof(shader_abi::EnvFitPush), VK_SHADER_STAGE_COMPUTE_BIT);
  blurPipelineLayout_ = gpu::createPipelineLayout(dev, b, sizeof(shader_abi::BlurPush), VK_SHADER_STAGE_COMPUTE_BIT);
  gpu::GraphicsPipelineDesc d;
  d.vertexSpirv = shaders::fullscreen_vert;
  d.fragmentSpirv = shaders::background_frag;
  d.layout = drawLayout_.get();
  d.colorFormats = {colorFormat};  // renders the cached background once per change; no depth
  d.cache = ctx.pipelineCache();
  drawPipeline_ = gpu::createGraphicsPipeline(dev, d);
  fitPipeline_ = gpu::createComputePipeline(dev, fitPipelineLayout_.get(), shaders::env_fit_comp, ctx.pipelineCache());
  blurPipeline_ = gpu::createComputePipeline(dev, blurPipelineLayout_.get(), shaders::blur_comp, ctx.pipelineCache());
}

void Environment::setImage(const Image8& image) {
  if (image.empty()) throw Error(ErrorKind::InvalidInput, "environment image is empty");
  ctx_.device().waitIdle();  // the previous image may still be drawn (the policy: gpu/device.h)
  source_ = gpu::uploadTexture(ctx_, boxDownsample(image, 2048));
  dirty_ = true;
}

void Environment::load(const std::filesystem::path& path) {
  ImageLimits enough;
  enough.enoughSide = 2048;  // setImage keeps no more
  setImage(loadImage8(path, enough));
}

void Environment::setBlurRadius(float pixels) { blur_ = std::clamp(pixels, 0.0f, 200.0f); }

bool Environment::prepare(VkCommandBuffer cmd, VkExtent2D viewport) {
  if (!source_ || viewport.width == 0 || viewport.height == 0) return false;
  // Half resolution: the blurred background is stretched by bilinear filtering (as the thesis did).
  const VkExtent2D size{std::max(1u, viewport.width / 2), std::max(1u, viewport.height / 2)};
  if (!dirty_ && viewport.width == preparedFor_.width && viewport.height == preparedFor_.height &&
      blur_ == preparedBlur_)
    return false;
  const VkDevice dev = ctx_.vkDevice();
  // Images and descriptors for this size (the old ones may be in flight: wait once).
  ctx_.device().waitIdle();  // (the policy: gpu/device.h)
  const gpu::ImageDesc desc{size.width, size.height, VK_FORMAT_R16G16B16A16_SFLOAT,
                            VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT};
  fitted_ = gpu::GpuImage(ctx_.device(), desc);
  scratch_ = gpu::GpuImage(ctx_.device(), desc);
  pool_ = gpu::createDescriptorPool(
      dev, 4, {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2}, {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 6}});
  const VkDescriptorSet fitSet = gpu::allocateDescriptorSet(dev, pool_.get(), fitLayout_.get());
  gpu::writeCombinedImageSampler(dev, fitSet, 0, source_.view(), linear_.get());
  gpu::writeStorageImage(dev, fitSet, 1, fitted_.view());
  const VkDescriptorSet horizontal = gpu::allocateDescriptorSet(dev, pool_.get(), blurLayout_.get());
  gpu::writeStorageImage(dev, horizontal, 0, fitted_.view());
  gpu::writeStorageImage(dev, horizontal, 1, scratch_.view());
  const VkDescriptorSet vertical = gpu::allocateDescriptorSet(dev, pool_.get(), blurLayout_.get());
  gpu::writeStorageImage(dev, vertical, 0, scratch_.view());
  gpu::writeStorageImage(dev, vertical, 1, fitted_.view());
  drawSet_ = gpu::allocateDescriptorSet(dev, pool_.get(), sampleLayout_.get());
  gpu::writeCombinedImageSampler(dev, drawSet_, 0, fitted_.view(), linear_.get());

  // Cover: crop the source's overflow symmetrically.
  const float srcAspect = float(source_.desc().width) / float(source_.desc().height);
  const float dstAspect = float(size.width) / float(size.height);
  shader_abi::EnvFitPush fit{glm::vec2(1.0f), glm::vec2(0.0f)};
  if (srcAspect > dstAspect) fit.uvScale.x = dstAspect / srcAspect;
  else
    fit.uvScale.y = srcAspect / dstAspect;
  fit.uvOffset = (glm::vec2(1.0f) - fit.uvScale) * 0.5f;

  auto groups = [](uint32_t n) { return (n + 7) / 8; };
  gpu::imageBarrier(cmd, fitted_.get(), VK_IMAGE_ASPECT_COLOR_BIT, gpu::state::Undefined, gpu::state::ComputeReadWrite);
  gpu::imageBarrier(cmd, scratch_.get(), VK_IMAGE_ASPECT_COLOR_BIT, gpu::state::Undefined,
                    gpu::state::ComputeReadWrite);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, fitPipeline_.get());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, fitPipelineLayout_.get(), 0, 1, &fitSet, 0, nullptr);
  vkCmdPushConstants(cmd, fitPipelineLayout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(fit), &fit);
  vkCmdDispatch(cmd, groups(size.width), groups(size.height), 1);
  gpu::computeToComputeBarrier(cmd);
  const float sigma = std::max(blur_ * 0.5f * 0.5f, 0.01f);  // radius is in full-size pixels; we work at half size
  const int radius = int(std::ceil(sigma * 2.5f));
  if (blur_ > 0.0f) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, blurPipeline_.get());
    for (int pass = 0; pass < 2; ++pass) {
      const shader_abi::BlurPush push{pass == 0 ? glm::ivec2(1, 0) : glm::ivec2(0, 1), sigma, radius};
      const VkDescriptorSet set = pass == 0 ? horizontal : vertical;
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, blurPipelineLayout_.get(), 0, 1, &set, 0, nullptr);
      vkCmdPushConstants(cmd, blurPipelineLayout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
      vkCmdDispatch(cmd, groups(size.width), groups(size.height), 1);
      gpu::computeToComputeBarrier(cmd);
    }
  }
  gpu::imageBarrier(cmd, fitted_.get(), VK_IMAGE_ASPECT_COLOR_BIT, gpu::state::ComputeReadWrite,
                    gpu::state::FragmentRead);
  // Stretch (bilinear) to full size, once, into the target's format.
  cached_ = gpu::GpuImage(ctx_.device(), {viewport.width, viewport.height, colorFormat_,
                                          VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
  gpu::ImageState cachedState = gpu::state::Undefined;
  gpu::beginPass(cmd, viewport, {cached_.get(), cached_.view(), &cachedState}, {}, glm::vec4(0.0f));
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, drawPipeline_.get());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, drawLayout_.get(), 0, 1, &drawSet_, 0, nullptr);
  vkCmdDraw(cmd, 3, 1, 0, 0);
  vkCmdEndRendering(cmd);
  gpu::imageBarrier(cmd, cached_.get(), VK_IMAGE_ASPECT_COLOR_BIT, cachedState, gpu::state::TransferSrc);
  preparedFor_ = viewport;
  preparedBlur_ = blur_;
  dirty_ = false;
  ++prepared_;
  return true;
}

bool Environment::copyTo(VkCommandBuffer cmd, VkImage target, gpu::ImageState& targetState) const {
  if (!source_ || !cached_) return false;
  gpu::ImageState discard = targetState;
  discard.layout = VK_IMAGE_LAYOUT_UNDEFINED;  // fully overwritten
  gpu::imageBarrier(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, discard, gpu::state::TransferDst);
  VkImageCopy region{};
  region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.extent = {cached_.desc().width, cached_.desc().height, 1};
  vkCmdCopyImage(cmd, cached_.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 1, &region);
  targetState = gpu::state::TransferDst;
  return true;
}

}  // namespace facestyler
