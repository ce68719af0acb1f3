#version 460
// Push: average the covered texels of a 2x2 block (premultiplied by coverage).
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba32f) uniform readonly image2D fine;
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D coarse;
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(coarse)))) return;
  ivec2 fineSize = imageSize(fine);
  vec4 sum = vec4(0.0);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) {
      ivec2 q = min(p * 2 + ivec2(x, y), fineSize - 1);
      vec4 t = imageLoad(fine, q);
      sum += vec4(t.rgb * t.a, t.a);
    }
  imageStore(coarse, p, sum.a > 1e-5 ? vec4(sum.rgb / sum.a, min(sum.a, 1.0)) : vec4(0.0));
}
