#version 460
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"
// The texels the blend did not write, over the whole map: with kResolve = 0
// the texels no triangle covers (drawn at the far plane, depth-tested against
// the bake's depth) take the filled pre-bake, confidence 0; with kResolve = 1
// (more views than one pass) every texel is resolved from the float
// accumulation: its albedo and confidence, or the pre-bake where none.
layout(set = 1, binding = 0) uniform sampler2D filled;  // pre-bake, holes filled: linear colour
layout(set = 1, binding = 1) uniform sampler2D accum;   // (linear colour x confidence, confidence), map size
layout(constant_id = 0) const int kResolve = 0;
layout(push_constant) uniform Push { BakePush pc; };
layout(location = 0) out vec4 outMap;
void main() {
  vec3 fill = textureLod(filled, gl_FragCoord.xy * pc.invMapSize, 0.0).rgb;
  if (kResolve == 0) {
    outMap = vec4(sqrt(fill), 0.0);
    return;
  }
  vec4 t = texelFetch(accum, ivec2(gl_FragCoord.xy), 0);
  vec3 c = t.a >= 0.5 / 255.0 ? t.rgb / t.a : fill;
  outMap = vec4(sqrt(c), t.a);
}
