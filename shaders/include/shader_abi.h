// Structures shared by C++ and GLSL. Included by both, so the CPU and GPU
// layouts cannot drift apart; the C++ side static_asserts the sizes.
#ifndef FACESTYLER_SHADER_ABI_H
#define FACESTYLER_SHADER_ABI_H

#ifdef __cplusplus
#include <glm/glm.hpp>
namespace facestyler::shader_abi {
using mat4 = glm::mat4;
using vec4 = glm::vec4;
#endif

// Push constants of the textured, lit mesh pipeline (mesh.vert / mesh.frag).
// At most 128 bytes: the smallest maxPushConstantsSize (lavapipe's).
// Lighting happens in object space: the host turns the light direction into
// the object's frame, so no normal matrix is needed.
struct MeshPush {
  mat4 mvp;       // object -> clip
  vec4 lightDir;  // object-space direction towards the light, w = ambient
  vec4 tint;      // multiplied with the texture; a = texture weight (0 = untextured)
};

// Views blended in one bake pass (bake.vert / bake.frag); more views take more passes.
#define FS_BAKE_VIEWS_PER_PASS 8

// Push constants of the depth-only pipeline (depth.vert).
struct DepthPush {
  mat4 clipFromModel;
};

#ifdef __cplusplus
static_assert(sizeof(MeshPush) == 96, "MeshPush must match the GLSL std430 layout");
static_assert(sizeof(DepthPush) == 64, "DepthPush must match std430");
}  // namespace facestyler::shader_abi
#endif
#endif
