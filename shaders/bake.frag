#version 460
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"
// Projective blending: each view's photograph at the interpolated texture
// coordinate, times the interpolated per-vertex weight (weights sum to one
// over all views). Output: (sum w*c, coverage); passes of 8 views add up.
layout(set = 0, binding = 0) uniform sampler2D photos[FS_BAKE_VIEWS_PER_PASS];

// Views in this pass, fixed when the pipeline is built: a software rasterizer
// runs both sides of a branch, so unused views must not exist at all. Array
// indices stay constant (variable ones need a feature lavapipe lacks).
layout(constant_id = 0) const int kViewCount = 1;
// 1 in the first pass (which carries the coverage), 0 in later ones.
layout(constant_id = 1) const int kFirstPass = 1;

layout(location = 0) in vec4 inUv[4];
layout(location = 4) in vec4 inWeight[2];
layout(location = 6) in float inCoverage;
layout(location = 0) out vec4 outAccum;
layout(push_constant) uniform Push { float seenWeight; } pc;

#define FS_UV(i) ((i % 2) == 0 ? inUv[i / 2].xy : inUv[i / 2].zw)
#define FS_VIEW(i) if (kViewCount > i) sum += texture(photos[i], FS_UV(i)).rgb * inWeight[i / 4][i % 4];

void main() {
  vec3 sum = vec3(0.0);
  FS_VIEW(0) FS_VIEW(1) FS_VIEW(2) FS_VIEW(3) FS_VIEW(4) FS_VIEW(5) FS_VIEW(6) FS_VIEW(7)
  // Alpha: confidence, the coverage relative to "seen" (1 = seen).
  outAccum = vec4(sum, kFirstPass == 1 ? clamp(inCoverage / pc.seenWeight, 0.0, 1.0) : 0.0);
}
