#version 460
// Writes a deterministic pattern into a storage image: the compute path's
// smoke test, and a known image for readback checks.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba8) uniform writeonly image2D target;
layout(push_constant) uniform Push { uvec2 size; uint seed; } pc;

void main() {
  uvec2 p = gl_GlobalInvocationID.xy;
  if (p.x >= pc.size.x || p.y >= pc.size.y) return;
  uint v = (p.x * 7u + p.y * 13u + pc.seed) & 255u;
  imageStore(target, ivec2(p), vec4(float(p.x & 255u), float(p.y & 255u), float(v), 255.0) / 255.0);
}
