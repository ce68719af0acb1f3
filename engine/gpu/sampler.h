// Samplers.
#pragma once

#include "gpu/device_handle.h"

namespace facestyler::gpu {

using Sampler = DeviceHandle<VkSampler, vkDestroySampler>;

// Bilinear (the thesis's GL_LINEAR for both minifying and magnifying), no mips.
Sampler createLinearSampler(VkDevice device, VkSamplerAddressMode address = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
Sampler createNearestSampler(VkDevice device);

}  // namespace facestyler::gpu
