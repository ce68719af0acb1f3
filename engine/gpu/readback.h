// The one readback path (tests, tools, bake passes, the player, the viewer's
// screenshots): copy an image into a host-cached buffer, make the copy visible
// to the host, and unpack it with its row pitch. The image is returned to the
// state it was in.
#pragma once

#include "gpu/barrier.h"
#include "gpu/buffer.h"
#include "gpu/gpu_image.h"
#include "image/image.h"

#include <vector>

namespace facestyler::gpu {

class Context;

// What is read back: one of our images, or one we do not own (a swapchain's).
struct ReadbackImage {
  VkImage image = VK_NULL_HANDLE;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
  uint32_t width = 0, height = 0;
  VkFormat format = VK_FORMAT_UNDEFINED;
  ReadbackImage(VkImage i, VkImageAspectFlags a, uint32_t w, uint32_t h, VkFormat f)
      : image(i), aspect(a), width(w), height(h), format(f) {}
  ReadbackImage(const GpuImage& i)  // NOLINT(google-explicit-constructor): every GpuImage reads back
      : ReadbackImage(i.get(), i.aspect(), i.desc().width, i.desc().height, i.desc().format) {}
};

// A readback buffer big enough for `image`, tightly packed.
Buffer createReadbackBuffer(const Device& device, const ReadbackImage& image);

// Records image -> buffer into `cmd`, image left in `current`; the buffer is
// host-readable once the submission's fence signals.
void recordReadback(VkCommandBuffer cmd, const ReadbackImage& image, const ImageState& current, const Buffer& buffer);

// Unpack a completed readback.
Image8 unpackImage8(const Buffer& buffer, const ReadbackImage& image);              // RGBA8 / BGRA8 formats
ImageF unpackImageF(const Buffer& buffer, const ReadbackImage& image);              // RGBA32F
std::vector<float> unpackFloats(const Buffer& buffer, const ReadbackImage& image);  // R32F / D32

// Convenience: record, submit, wait, unpack.
Image8 readbackImage8(Context& ctx, const GpuImage& image, const ImageState& current);
ImageF readbackImageF(Context& ctx, const GpuImage& image, const ImageState& current);
std::vector<float> readbackFloats(Context& ctx, const GpuImage& image, const ImageState& current);

}  // namespace facestyler::gpu
