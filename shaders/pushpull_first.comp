#version 460
// Push, first level: the bake's (colour, confidence) at full size -> half size.
// Each 2x2 block averages colour weighted by confidence.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform sampler2D accum;  // sRGB8: fetches decode to linear
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2D coarse;
layout(push_constant) uniform Push { float seenWeight; } pc;
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(coarse)))) return;
  ivec2 fineSize = textureSize(accum, 0);
  vec4 sum = vec4(0.0);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) {
      vec4 t = texelFetch(accum, min(p * 2 + ivec2(x, y), fineSize - 1), 0);
      sum += vec4(t.rgb * t.a, t.a);
    }
  imageStore(coarse, p, sum.a > 1e-5 ? vec4(sum.rgb / sum.a, min(sum.a, 1.0)) : vec4(0.0));
}
