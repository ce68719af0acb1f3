#version 460
// Pull: texels not fully covered take the (bilinear) coarser level's colour.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform sampler2D coarse;
layout(set = 0, binding = 1, rgba32f) uniform image2D fine;
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(fine);
  if (any(greaterThanEqual(p, size))) return;
  vec4 t = imageLoad(fine, p);
  if (t.a >= 1.0) return;
  vec3 c = textureLod(coarse, (vec2(p) + 0.5) / vec2(size), 0.0).rgb;
  imageStore(fine, p, vec4(t.rgb * t.a + c * (1.0 - t.a), 1.0));
}
