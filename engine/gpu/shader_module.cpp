#include "gpu/internal/shader_module.h"

#include "core/error.h"
#include "gpu/check.h"

namespace facestyler::gpu {

ShaderModule createShaderModule(VkDevice device, std::span<const uint32_t> spirv) {
  if (spirv.size() < 5 || spirv[0] != 0x07230203u) throw Error(ErrorKind::InvalidInput, "not a SPIR-V module");
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = spirv.size_bytes();
  info.pCode = spirv.data();
  VkShaderModule module = VK_NULL_HANDLE;
  FS_VK_CHECK(vkCreateShaderModule(device, &info, nullptr, &module));
  return ShaderModule(device, module);
}

}  // namespace facestyler::gpu
