#version 460
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"
// Textured (or smooth-shaded) head with one directional light.
layout(push_constant) uniform Push { AnimatedPush pc; };
layout(set = 0, binding = 0) uniform sampler2D albedo;
layout(location = 0) in vec3 inNormal;
layout(location = 1) in vec2 inUv;
layout(location = 0) out vec4 outColor;
void main() {
  vec3 n = normalize(inNormal);
  float diffuse = abs(dot(n, normalize(pc.lightDir.xyz)));  // two-sided: lids and hair are seen from inside too
  float light = pc.lightDir.w + (1.0 - pc.lightDir.w) * diffuse;
  vec3 tex = mix(vec3(1.0), texture(albedo, inUv).rgb, pc.tint.a);
  outColor = vec4(tex * pc.tint.rgb * light, 1.0);
}
