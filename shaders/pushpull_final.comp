#version 460
// Pull, last level, and encode: texels not fully seen take the coarser level's
// (bilinear) colour; the result is written as 8-bit sRGB with alpha = seen.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform sampler2D accum;  // (colour, confidence), sRGB8
layout(set = 0, binding = 1) uniform sampler2D coarse;
layout(set = 0, binding = 2, rgba8) uniform writeonly image2D outMap;
// sRGB encoding as a table over sqrt(linear): 1025 entries, interpolated (exact to
// well under one 8-bit level; pow() per channel is the slowest part of this pass
// on a software rasterizer).
layout(set = 0, binding = 3, std430) readonly buffer Encode { float srgbOfSqrt[]; };
layout(push_constant) uniform Push { float seenWeight; } pc;
float toSrgb(float c) {
  float f = sqrt(clamp(c, 0.0, 1.0)) * 1024.0;
  int i = min(int(f), 1023);
  return mix(srgbOfSqrt[i], srgbOfSqrt[i + 1], f - float(i));
}
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(outMap);
  if (any(greaterThanEqual(p, size))) return;
  vec4 t = texelFetch(accum, p, 0);
  vec3 c = t.rgb;
  if (t.a < 1.0) c = c * t.a + textureLod(coarse, (vec2(p) + 0.5) / vec2(size), 0.0).rgb * (1.0 - t.a);
  imageStore(outMap, p, vec4(toSrgb(c.r), toSrgb(c.g), toSrgb(c.b), t.a >= 0.999 ? 1.0 : 0.0));
}
