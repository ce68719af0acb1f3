#version 460
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"
#include "view_weight.h"
// Projective blending: every view's photograph, weighted by facing, image
// bounds and visibility (its depth map), accumulated as (sum w*c, sum w).
layout(set = 0, binding = 0, std140) uniform Bake { BakeUniforms bake; };
layout(set = 0, binding = 1) uniform sampler2D photos[FS_BAKE_VIEWS_PER_PASS];
layout(set = 0, binding = 2) uniform sampler2D depthMaps[FS_BAKE_VIEWS_PER_PASS];

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 0) out vec4 outAccum;

// Constant array indices (an unrolled loop): sampler arrays indexed by a
// variable need a device feature lavapipe lacks.
void addView(const int i, vec3 n, inout vec4 sum) {
  BakeViewData v = bake.views[i];
  vec2 uv = (v.imageFromModel * vec4(inPosition, 1.0)).xy;
  float w = viewWeight(dot(n, v.forward.xyz), uv, v.params.x, v.params.y);
  if (w <= 0.0) return;
  vec4 clip = v.clipFromModel * vec4(inPosition, 1.0);
  float stored = texture(depthMaps[i], clip.xy * 0.5 + 0.5).r;
  if (clip.z > stored + v.forward.w) return;  // hidden in this view
  sum += vec4(texture(photos[i], uv).rgb * w, w);
}

#define FS_VIEW(i) if (count > i) addView(i, n, sum);

void main() {
  vec3 n = normalize(inNormal);
  vec4 sum = vec4(0.0);
  int count = int(bake.counts.x);
  FS_VIEW(0) FS_VIEW(1) FS_VIEW(2) FS_VIEW(3) FS_VIEW(4) FS_VIEW(5) FS_VIEW(6) FS_VIEW(7)
  outAccum = sum;
}
