#version 460
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"
// One direction of a separable Gaussian blur (the thesis: a blurred
// environment keeps the eye on the face). Run once per image, size or radius.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba16f) uniform readonly image2D source;
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2D target;
layout(push_constant) uniform Push { BlurPush pc; };
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(target);
  if (any(greaterThanEqual(p, size))) return;
  vec3 sum = vec3(0.0);
  float total = 0.0;
  for (int i = -pc.radius; i <= pc.radius; ++i) {
    float w = exp(-0.5 * float(i * i) / (pc.sigma * pc.sigma));
    sum += imageLoad(source, clamp(p + pc.direction * i, ivec2(0), size - 1)).rgb * w;
    total += w;
  }
  imageStore(target, p, vec4(sum / total, 1.0));
}
