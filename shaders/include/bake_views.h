// The projective blend shared by the bake's fragment shaders: every view of
// the pass sampled at its interpolated texture coordinate and weighted by its
// interpolated per-vertex weight (weights sum to one over all views).
//
// Photographs are sampled as raw sRGB bytes (UNORM) and decoded by squaring:
// gamma 2 is within a few percent of sRGB's curve, and it makes the blend
// linear-light while a single view's texel round-trips exactly (sqrt of its
// square). Decoding in the sampler would cost lavapipe a table lookup per
// fetched texel; this costs a multiply.
#ifndef FACESTYLER_BAKE_VIEWS_H
#define FACESTYLER_BAKE_VIEWS_H

#include "sh_light.h"
#include "view_weight.h"

layout(set = 0, binding = 0) uniform sampler2D photos[FS_BAKE_VIEWS_PER_PASS];
// Each view's light, divided out of its photograph: the map holds albedo.
layout(set = 0, binding = 1, std140) uniform Lights { BakeLights lights; };

// Views in this pass, fixed when the pipeline is built: a software rasterizer
// runs both sides of a branch, so unused views must not exist at all. Array
// indices stay constant (variable ones need a feature lavapipe lacks).
layout(constant_id = 0) const int kViewCount = 1;

layout(location = 0) in vec4 inUv[4];      // views (0, 1), (2, 3), (4, 5), (6, 7)
layout(location = 4) in vec4 inWeight[2];  // views 0-3, 4-7
layout(location = 6) in float inCoverage;  // total raw weight of all views
layout(location = 7) in vec3 inNormal;     // model space
layout(push_constant) uniform Push { BakePush pc; };

#define FS_UV(i) ((i % 2) == 0 ? inUv[i / 2].xy : inUv[i / 2].zw)
// A photograph's alpha is the person mask (1 = person, fading to 0 at the
// silhouette and over the background; 1 everywhere for unmasked photos). Its
// colour, decoded, is divided by its view's light at the texel's normal (no
// lower than the floor) and capped: albedo.
#define FS_VIEW(i)                                                                 \
  if (kViewCount > i) {                                                            \
    vec4 c = texture(photos[i], FS_UV(i));                                         \
    float w = inWeight[i / 4][i % 4] * (lights.view[i].flags.x > 0.5 ? c.a : 1.0); \
    vec3 e = max(shIrradiance(lights.view[i].sh, n), vec3(lights.view[i].cap.w));  \
    sum += vec4(min(c.rgb * c.rgb / e, lights.view[i].cap.rgb) * w, w);            \
  }

// This pass's views blended: (linear-light colour x weight, weight). Without
// masks the weight is the views' share of the texel (1 in one pass); masks
// take the background's share away.
// clang-format off
vec4 blendViews() {
  vec4 sum = vec4(0.0);
  vec3 n = normalize(inNormal);
  FS_VIEW(0) FS_VIEW(1) FS_VIEW(2) FS_VIEW(3) FS_VIEW(4) FS_VIEW(5) FS_VIEW(6) FS_VIEW(7)
  return sum;
}
// clang-format on

// How sure the texel is (view_weight.h).
float confidence() { return bakeConfidence(inCoverage, pc.seenWeight); }

#endif
