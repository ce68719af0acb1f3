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
using vec2 = glm::vec2;
#define FS_INLINE inline
#else
#define FS_INLINE
#endif

// facing: cos of the angle between the surface normal and the direction to the camera.
// uv: image coordinate in [0, 1]; edge: width of the fade-out at the image border.
// Weight = facing squared, faded out linearly towards the image border.
FS_INLINE float viewWeight(float facing, vec2 uv, float edge) {
  float f = max(facing, 0.0f);
  vec2 border = min(uv, 1.0f - uv);  // distance to the nearest edge, per axis
  float b = clamp(min(border.x, border.y) / edge, 0.0f, 1.0f);
  return f * f * b;
}

// How sure a texel of the map is, from the views' total raw weight: 1 = seen
// (a view within 60 degrees when seenWeight is 0.25). Below that it falls with
// the cube of the weight: a texel seen only at a grazing angle holds a few
// photograph pixels stretched over many texels (the face's edge smeared over
// the side of the head), so at 75 degrees (about a quarter of the weight) it
// keeps 2% of the photograph and takes the fill, and it feeds the hole filling
// as little.
FS_INLINE float bakeConfidence(float coverage, float seenWeight) {
  float c = clamp(coverage / seenWeight, 0.0f, 1.0f);
  return c * c * c;
}

#ifdef __cplusplus
}  // namespace facestyler::shader_abi
#endif
#endif
