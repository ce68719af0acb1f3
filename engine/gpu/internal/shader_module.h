// Shader modules from the SPIR-V embedded at build time (<embedded_shaders.h>).
#pragma once

#include "gpu/device_handle.h"

#include <cstdint>
#include <span>

namespace facestyler::gpu {

using ShaderModule = DeviceHandle<VkShaderModule, vkDestroyShaderModule>;

ShaderModule createShaderModule(VkDevice device, std::span<const uint32_t> spirv);

}  // namespace facestyler::gpu
