#include "gpu/readback.h"

#include "core/error.h"
#include "gpu/context.h"

#include <cstring>

namespace facestyler::gpu {

Buffer createReadbackBuffer(const Device& device, const ReadbackImage& image) {
  const VkDeviceSize size = VkDeviceSize(image.width) * image.height * texelSize(image.format);
  return Buffer(device, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback);
}

void recordReadback(VkCommandBuffer cmd, const ReadbackImage& image, const ImageState& current, const Buffer& buffer) {
  imageBarrier(cmd, image.image, image.aspect, current, state::TransferSrc);
  VkBufferImageCopy region{};
  region.bufferRowLength = 0;  // tightly packed: row pitch = width * texel size
  region.imageSubresource = {image.aspect, 0, 0, 1};
  region.imageExtent = {image.width, image.height, 1};
  vkCmdCopyImageToBuffer(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer.get(), 1, &region);
  imageBarrier(cmd, image.image, image.aspect, state::TransferSrc, current);
  bufferBarrier(cmd, buffer.get(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

Image8 unpackImage8(const Buffer& buffer, const ReadbackImage& image) {
  const VkFormat f = image.format;
  const bool bgra = f == VK_FORMAT_B8G8R8A8_UNORM || f == VK_FORMAT_B8G8R8A8_SRGB;
  if (!bgra && f != VK_FORMAT_R8G8B8A8_UNORM && f != VK_FORMAT_R8G8B8A8_SRGB)
    throw Error(ErrorKind::InvalidInput, "readback: image is not an 8-bit RGBA format");
  buffer.invalidate();
  Image8 out(int(image.width), int(image.height));
  const size_t rowPitch = size_t(image.width) * 4;
  for (int y = 0; y < out.height; ++y) {
    const std::byte* row = buffer.mapped() + size_t(y) * rowPitch;
    std::memcpy(out.at(0, y), row, rowPitch);
    if (bgra)
      for (int x = 0; x < out.width; ++x) std::swap(out.at(x, y)[0], out.at(x, y)[2]);
  }
  return out;
}

ImageF unpackImageF(const Buffer& buffer, const ReadbackImage& image) {
  if (image.format != VK_FORMAT_R32G32B32A32_SFLOAT)
    throw Error(ErrorKind::InvalidInput, "readback: image is not RGBA32F");
  buffer.invalidate();
  ImageF out(int(image.width), int(image.height));
  std::memcpy(out.pixels.data(), buffer.mapped(), out.byteSize());
  return out;
}

std::vector<float> unpackFloats(const Buffer& buffer, const ReadbackImage& image) {
  const VkFormat f = image.format;
  if (f != VK_FORMAT_R32_SFLOAT && f != VK_FORMAT_D32_SFLOAT)
    throw Error(ErrorKind::InvalidInput, "readback: image is not a 32-bit float format");
  buffer.invalidate();
  std::vector<float> out(size_t(image.width) * image.height);
  std::memcpy(out.data(), buffer.mapped(), out.size() * sizeof(float));
  return out;
}

namespace {

Buffer readback(Context& ctx, const GpuImage& image, const ImageState& current) {
  Buffer buffer = createReadbackBuffer(ctx.device(), image);
  ctx.immediate([&](VkCommandBuffer cmd) { recordReadback(cmd, image, current, buffer); });
  return buffer;
}

}  // namespace

Image8 readbackImage8(Context& ctx, const GpuImage& image, const ImageState& current) {
  return unpackImage8(readback(ctx, image, current), image);
}

ImageF readbackImageF(Context& ctx, const GpuImage& image, const ImageState& current) {
  return unpackImageF(readback(ctx, image, current), image);
}

std::vector<float> readbackFloats(Context& ctx, const GpuImage& image, const ImageState& current) {
  return unpackFloats(readback(ctx, image, current), image);
}

}  // namespace facestyler::gpu
