#version 460
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"
// Push: each coarse texel averages a block of fine ones (premultiplied:
// colour x confidence, confidence). Its confidence is their sum over
// FS_PUSHPULL_SATURATE texels' worth, at most 1: a block needs a fair share of
// seen texels to be sure, so far from what the photographs saw the fill fades
// into the coarsest level (the person's own colour, when given) instead of
// stretching the nearest edge. Blocks of 4x4 keep the pyramid short (each
// level is a dispatch and a barrier).
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba32f) uniform readonly image2D fine;
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D coarse;
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(coarse)))) return;
  ivec2 fineSize = imageSize(fine);
  vec4 sum = vec4(0.0);
  for (int y = 0; y < FS_PUSHPULL_FACTOR; ++y)
    for (int x = 0; x < FS_PUSHPULL_FACTOR; ++x) sum += imageLoad(fine, min(p * FS_PUSHPULL_FACTOR + ivec2(x, y), fineSize - 1));
  float a = min(sum.a / FS_PUSHPULL_SATURATE, 1.0);
  imageStore(coarse, p, sum.a > 1e-5 ? vec4(sum.rgb / sum.a * a, a) : vec4(0.0));
}
