// Light as second-order spherical harmonics (9 coefficients per channel):
// irradiance E(n) = sum_k c_k Y_k(n) over the real SH basis below, n a unit
// normal in the head's model space (y up, the face towards +z). Shared by
// GLSL (the bake divides it out, the renderers multiply it back in) and C++
// (the fit, the lighting file, the CPU renders), so both evaluate the same.
#ifndef FACESTYLER_SH_LIGHT_H
#define FACESTYLER_SH_LIGHT_H

#ifdef __cplusplus
#include <glm/glm.hpp>
namespace facestyler::shader_abi {
using vec3 = glm::vec3;
#endif
#ifndef FS_INLINE
#ifdef __cplusplus
#define FS_INLINE inline
#else
#define FS_INLINE
#endif
#endif

#define FS_SH_COEFFICIENTS 9

// The basis, in the order Y00, Y1-1, Y10, Y11, Y2-2, Y2-1, Y20, Y21, Y22
// (the order of the lighting file's coefficients).
FS_INLINE float shBasis(int k, vec3 n) {
  if (k == 0) return 0.282095f;
  if (k == 1) return 0.488603f * n.y;
  if (k == 2) return 0.488603f * n.z;
  if (k == 3) return 0.488603f * n.x;
  if (k == 4) return 1.092548f * n.x * n.y;
  if (k == 5) return 1.092548f * n.y * n.z;
  if (k == 6) return 0.315392f * (3.0f * n.z * n.z - 1.0f);
  if (k == 7) return 1.092548f * n.x * n.z;
  return 0.546274f * (n.x * n.x - n.y * n.y);
}

#ifdef __cplusplus
}  // namespace facestyler::shader_abi
#else
// E(n) for 9 RGB coefficients (xyz of each vec4).
vec3 shIrradiance(vec4 c[FS_SH_COEFFICIENTS], vec3 n) {
  vec3 e = c[0].xyz * 0.282095;
  e += c[1].xyz * (0.488603 * n.y) + c[2].xyz * (0.488603 * n.z) + c[3].xyz * (0.488603 * n.x);
  e += c[4].xyz * (1.092548 * n.x * n.y) + c[5].xyz * (1.092548 * n.y * n.z);
  e += c[6].xyz * (0.315392 * (3.0 * n.z * n.z - 1.0)) + c[7].xyz * (1.092548 * n.x * n.z);
  e += c[8].xyz * (0.546274 * (n.x * n.x - n.y * n.y));
  return e;
}
#endif

#endif
