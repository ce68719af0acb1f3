// How much one photograph contributes to a point of the head: the thesis's
// texture weight (facing, image bounds; visibility is tested separately).
// Shared by GLSL (bake.frag) and C++ (bake/view_weights.cpp).
#ifndef FACESTYLER_VIEW_WEIGHT_H
#define FACESTYLER_VIEW_WEIGHT_H

#ifdef __cplusplus
#include <glm/glm.hpp>
namespace facestyler::shader_abi {
using glm::clamp;
using glm::max;
using glm::min;
using glm::pow;
using glm::smoothstep;
using vec2 = glm::vec2;
#define FS_INLINE inline
#else
#define FS_INLINE
#endif

// facing: cos of the angle between the surface normal and the direction to the camera.
// uv: image coordinate in [0, 1]; edge: width of the fade-out at the image border.
FS_INLINE float viewWeight(float facing, vec2 uv, float edge, float exponent) {
  if (uv.x < 0.0f || uv.y < 0.0f || uv.x > 1.0f || uv.y > 1.0f) return 0.0f;
  float f = pow(max(facing, 0.0f), exponent);
  float b = smoothstep(0.0f, edge, uv.x) * smoothstep(0.0f, edge, 1.0f - uv.x) * smoothstep(0.0f, edge, uv.y) *
            smoothstep(0.0f, edge, 1.0f - uv.y);
  return f * b;
}

#ifdef __cplusplus
}  // namespace facestyler::shader_abi
#endif
#endif
