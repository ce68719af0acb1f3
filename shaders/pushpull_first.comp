#version 460
// Push, first level: the bake's (colour, coverage) at full size -> half size.
// A texel's confidence is its coverage relative to "seen" (clamped to 1);
// each 2x2 block averages colour weighted by confidence.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba32f) uniform readonly image2D accum;
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D coarse;
layout(push_constant) uniform Push { float seenWeight; } pc;
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(coarse)))) return;
  ivec2 fineSize = imageSize(accum);
  vec4 sum = vec4(0.0);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) {
      vec4 t = imageLoad(accum, min(p * 2 + ivec2(x, y), fineSize - 1));
      float confidence = clamp(t.a / pc.seenWeight, 0.0, 1.0);
      sum += vec4(t.rgb * confidence, confidence);
    }
  imageStore(coarse, p, sum.a > 1e-5 ? vec4(sum.rgb / sum.a, min(sum.a, 1.0)) : vec4(0.0));
}
