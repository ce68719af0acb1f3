#include "gpu/upload.h"

#include "gpu/context.h"

namespace facestyler::gpu {

Buffer uploadBuffer(Context& ctx, std::span<const std::byte> bytes, VkBufferUsageFlags usage) {
  Buffer staging(ctx.device(), bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::Upload);
  staging.write(bytes);
  Buffer buffer(ctx.device(), bytes.size(), usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::DeviceLocal);
  ctx.immediate([&](VkCommandBuffer cmd) {
    VkBufferCopy region{0, 0, bytes.size()};
    vkCmdCopyBuffer(cmd, staging.get(), buffer.get(), 1, &region);
    bufferBarrier(cmd, buffer.get(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_VERTEX_INPUT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                  VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT | VK_ACCESS_2_SHADER_READ_BIT |
                      VK_ACCESS_2_UNIFORM_READ_BIT);
  });
  return buffer;
}

void recordImageUpload(VkCommandBuffer cmd, const Buffer& staging, const GpuImage& image, const ImageState& before,
                       const ImageState& after) {
  imageBarrier(cmd, image.get(), image.aspect(), before, state::TransferDst);
  VkBufferImageCopy region{};
  region.imageSubresource = {image.aspect(), 0, 0, 1};
  region.imageExtent = {image.desc().width, image.desc().height, 1};
  vkCmdCopyBufferToImage(cmd, staging.get(), image.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  imageBarrier(cmd, image.get(), image.aspect(), state::TransferDst, after);
}

namespace {

GpuImage uploadPixels(Context& ctx, std::span<const std::byte> bytes, int width, int height, VkFormat format,
                      VkImageUsageFlags extraUsage) {
  Buffer staging(ctx.device(), bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::Upload);
  staging.write(bytes);
  return uploadTexture(ctx, staging, width, height, format, extraUsage);
}

}  // namespace

GpuImage uploadTexture(Context& ctx, const Buffer& staging, int width, int height, VkFormat format,
                       VkImageUsageFlags extraUsage) {
  GpuImage image(ctx.device(), {uint32_t(width), uint32_t(height), format,
                                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                    VK_IMAGE_USAGE_TRANSFER_SRC_BIT | extraUsage});
  ctx.immediate([&](VkCommandBuffer cmd) {
    recordImageUpload(cmd, staging, image, state::Undefined, state::ShaderRead);
  });
  return image;
}

GpuImage uploadTexture(Context& ctx, const Image8& image, VkFormat format, VkImageUsageFlags extraUsage) {
  return uploadPixels(ctx, std::as_bytes(std::span(image.pixels)), image.width, image.height, format, extraUsage);
}

GpuImage uploadTexture(Context& ctx, const ImageF& image, VkImageUsageFlags extraUsage) {
  return uploadPixels(ctx, std::as_bytes(std::span(image.pixels)), image.width, image.height,
                      VK_FORMAT_R32G32B32A32_SFLOAT, extraUsage);
}

}  // namespace facestyler::gpu
