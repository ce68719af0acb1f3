// The one readback path (tests, tools, bake passes): copy an image into a
// host-cached buffer, make the copy visible to the host, and unpack it with
// its row pitch. The image is returned to the state it was in.
#pragma once

#include "gpu/barrier.h"
#include "gpu/buffer.h"
#include "gpu/gpu_image.h"
#include "image/image.h"

#include <vector>

namespace facestyler::gpu {

class Context;

// A readback buffer big enough for `image`, tightly packed.
Buffer createReadbackBuffer(const Device& device, const GpuImage& image);

// Records image -> buffer into `cmd`, image left in `current`; the buffer is
// host-readable once the submission's fence signals.
void recordReadback(VkCommandBuffer cmd, const GpuImage& image, const ImageState& current, const Buffer& buffer);

// Unpack a completed readback.
Image8 unpackImage8(const Buffer& buffer, const GpuImage& image);   // RGBA8 / BGRA8 formats
ImageF unpackImageF(const Buffer& buffer, const GpuImage& image);   // RGBA32F
std::vector<float> unpackFloats(const Buffer& buffer, const GpuImage& image);  // R32F / D32

// Convenience: record, submit, wait, unpack.
Image8 readbackImage8(Context& ctx, const GpuImage& image, const ImageState& current);
ImageF readbackImageF(Context& ctx, const GpuImage& image, const ImageState& current);
std::vector<float> readbackFloats(Context& ctx, const GpuImage& image, const ImageState& current);

}  // namespace facestyler::gpu
