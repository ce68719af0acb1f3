#version 460
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"
// Pull: texels not fully covered take the (bilinear) coarser level's colour
// for the share they lack. Levels hold premultiplied (colour x confidence,
// confidence); after the pull a level is fully confident. The coarsest level
// is replaced by the prior colour when one is given (the person's skin or
// hair), so what no photograph saw fades into it.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform sampler2D coarse;
layout(set = 0, binding = 1, rgba32f) uniform image2D fine;
layout(push_constant) uniform Push { PushPullPush pc; };
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(fine);
  if (any(greaterThanEqual(p, size))) return;
  vec4 t = imageLoad(fine, p);
  if (t.a >= 1.0) return;
  vec4 c = textureLod(coarse, (vec2(p) + 0.5) / vec2(size), 0.0);
  vec3 colour = c.rgb / max(c.a, 1e-6);  // the coarser level, pulled (a = 1), or the unpulled top
  if (pc.prior.w > 0.5) colour = pc.prior.rgb;  // the step from the coarsest level, with a prior
  imageStore(fine, p, vec4(t.rgb + colour * (1.0 - t.a), 1.0));
}
