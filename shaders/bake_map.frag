#version 460
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"
#include "bake_views.h"
// The face map in one pass (up to 8 views): encoded colour, alpha = seen.
// Triangles whose every corner was seen (and no photograph is masked) skip the
// fill; the others fade into the filled pre-bake as the views' confidence, or
// the share of their weight on the person, drops.
layout(set = 1, binding = 0) uniform sampler2D filled;  // pre-bake, holes filled: linear colour
layout(constant_id = 1) const int kFill = 0;
layout(location = 0) out vec4 outMap;
void main() {
  vec4 b = blendViews();
  vec3 c = b.rgb;
  float seen = 1.0;
  if (kFill == 1) {
    float confidence = confidence() * b.a;
    vec3 fill = textureLod(filled, gl_FragCoord.xy * pc.invMapSize, 0.0).rgb;
    c = mix(fill, b.rgb / max(b.a, 1e-6), confidence);
    seen = step(FS_BAKE_SEEN_CONFIDENCE, confidence);
  }
  outMap = vec4(sqrt(c), seen);
}
