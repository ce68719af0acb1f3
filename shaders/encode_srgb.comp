#version 460
// Final face map: filled linear colour -> 8-bit sRGB; alpha = 1 where a view saw the texel.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba16f) uniform readonly image2D filled;
layout(set = 0, binding = 1, rgba16f) uniform readonly image2D accum;
layout(set = 0, binding = 2, rgba8) uniform writeonly image2D outMap;
layout(push_constant) uniform Push { float seenWeight; } pc;
vec3 toSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(outMap)))) return;
  vec3 c = imageLoad(filled, p).rgb;
  float seen = imageLoad(accum, p).a >= pc.seenWeight ? 1.0 : 0.0;
  imageStore(outMap, p, vec4(toSrgb(c), seen));
}
