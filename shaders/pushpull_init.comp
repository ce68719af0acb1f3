#version 460
// Accumulated (sum w*c, sum w) -> colour and coverage (level 0 of the pyramid).
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba16f) uniform readonly image2D accum;
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2D level0;
// Total weight at which a texel counts as seen (a view facing it within ~75 degrees);
// below it, the texel's own colour is trusted in proportion and push-pull fills the rest.
layout(push_constant) uniform Push { float seenWeight; } pc;
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(level0)))) return;
  vec4 a = imageLoad(accum, p);
  imageStore(level0, p, a.a > 1e-6 ? vec4(a.rgb / a.a, min(a.a / pc.seenWeight, 1.0)) : vec4(0.0));
}
