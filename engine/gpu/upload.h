// Staging uploads: CPU data -> host-visible staging buffer -> device-local
// buffer or image, with the barriers that make it visible to shaders.
#pragma once

#include "gpu/barrier.h"
#include "gpu/buffer.h"
#include "gpu/gpu_image.h"
#include "image/image.h"

#include <cstddef>
#include <span>

namespace facestyler::gpu {

class Context;

// A device-local buffer holding `bytes`.
Buffer uploadBuffer(Context& ctx, std::span<const std::byte> bytes, VkBufferUsageFlags usage);

// A sampled texture (R8G8B8A8_SRGB by default, or _UNORM for data), ready in
// ShaderRead state.
GpuImage uploadTexture(Context& ctx, const Image8& image, VkFormat format = VK_FORMAT_R8G8B8A8_SRGB,
                       VkImageUsageFlags extraUsage = 0);
GpuImage uploadTexture(Context& ctx, const ImageF& image, VkImageUsageFlags extraUsage = 0);
// The same from texels already in a staging buffer (kept by the caller).
GpuImage uploadTexture(Context& ctx, const Buffer& staging, int width, int height,
                       VkFormat format = VK_FORMAT_R8G8B8A8_SRGB, VkImageUsageFlags extraUsage = 0);

// Records a staging->image copy into `cmd` (per-frame re-uploads). `staging`
// must hold the image's texels tightly packed; the image ends in `after`.
void recordImageUpload(VkCommandBuffer cmd, const Buffer& staging, const GpuImage& image, const ImageState& before,
                       const ImageState& after);

}  // namespace facestyler::gpu
