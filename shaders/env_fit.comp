#version 460
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"
// Scale the environment image to cover the target (keeping its aspect ratio,
// cropping the overflow, never stretching), box-averaging when shrinking.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform sampler2D source;
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2D target;
layout(push_constant) uniform Push { EnvFitPush pc; };
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(target);
  if (any(greaterThanEqual(p, size))) return;
  vec2 texel = pc.uvScale / vec2(size);  // one target pixel in source uv
  vec3 sum = vec3(0.0);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) {
      vec2 uv = pc.uvOffset + (vec2(p) + vec2(0.25 + 0.5 * x, 0.25 + 0.5 * y)) * texel;
      sum += textureLod(source, uv, 0.0).rgb;
    }
  imageStore(target, p, vec4(sum * 0.25, 1.0));
}
