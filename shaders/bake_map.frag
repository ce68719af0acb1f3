#version 460
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"
#include "bake_views.h"
// The map in one pass (up to 8 views): the photographs' blended albedo,
// encoded, and alpha = how sure it is (the confidence the views give it, times
// the share of their weight on the person). Triangles whose every corner was
// seen (and no photograph is masked) are sure; a texel nothing reliable saw
// (confidence 0) holds the filled pre-bake. What the confidence leaves open is
// completed on the CPU (fill/map_completion.h): mirror, skin detail, membrane.
layout(set = 1, binding = 0) uniform sampler2D filled;  // pre-bake, holes filled: linear colour
layout(constant_id = 1) const int kFill = 0;
layout(location = 0) out vec4 outMap;
void main() {
  vec4 b = blendViews();
  vec3 c = b.rgb;
  float sure = 1.0;
  if (kFill == 1) {
    sure = confidence() * b.a;
    vec3 fill = textureLod(filled, gl_FragCoord.xy * pc.invMapSize, 0.0).rgb;
    c = b.a > 1e-6 ? b.rgb / b.a : fill;
    if (sure < 0.5 / 255.0) c = fill;
  }
  outMap = vec4(sqrt(c), sure);
}
