#version 460
// Pull, last level, and encode. Texels the views saw keep the bake's own sRGB
// bytes (read through a UNORM view: no decode, no encode); the others blend in
// the coarser level's (bilinear) colour by their confidence. Alpha = seen.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform sampler2D accumRaw;  // sRGB-encoded colour, confidence
layout(set = 0, binding = 1) uniform sampler2D coarse;    // linear
layout(set = 0, binding = 2, rgba8) uniform writeonly image2D outMap;
// sRGB encoding as a table over sqrt(linear) (1025 entries, interpolated).
layout(set = 0, binding = 3, std430) readonly buffer Encode { float srgbOfSqrt[]; };
layout(push_constant) uniform Push { float seenWeight; } pc;
float toSrgb(float c) {
  float f = sqrt(clamp(c, 0.0, 1.0)) * 1024.0;
  int i = min(int(f), 1023);
  return mix(srgbOfSqrt[i], srgbOfSqrt[i + 1], f - float(i));
}
vec3 toLinear(vec3 s) { return mix(s / 12.92, pow((s + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), s)); }
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(outMap);
  if (any(greaterThanEqual(p, size))) return;
  vec4 t = texelFetch(accumRaw, p, 0);
  if (t.a >= 0.999) {
    imageStore(outMap, p, vec4(t.rgb, 1.0));
    return;
  }
  vec3 c = toLinear(t.rgb) * t.a + textureLod(coarse, (vec2(p) + 0.5) / vec2(size), 0.0).rgb * (1.0 - t.a);
  imageStore(outMap, p, vec4(toSrgb(c.r), toSrgb(c.g), toSrgb(c.b), 0.0));
}
