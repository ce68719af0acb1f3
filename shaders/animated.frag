#version 460
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"
// Textured (or smooth-shaded) head: the albedo times the scene's light
// (spherical harmonics: the photograph's own, a studio's, or flat), evaluated
// per vertex in world space (animated.vert), so it stays as the head turns.
layout(push_constant) uniform Push { AnimatedPush pc; };
layout(set = 0, binding = 0) uniform sampler2D albedo;
layout(location = 0) in vec3 inLightFront;
layout(location = 1) in vec2 inUv;
layout(location = 2) in vec3 inLightBack;
layout(location = 0) out vec4 outColor;
void main() {
  // Two-sided parts (lids, hair, mouth) are seen from inside too: the light at the opposite normal.
  vec3 light = gl_FrontFacing ? inLightFront : inLightBack;
  vec4 t = texture(albedo, inUv);
  vec3 tex = mix(vec3(1.0), t.rgb, pc.tint.a);
  // part.z = 1: the map's alpha is the surface's opacity (the hair shell's soft edges).
  float alpha = pc.part.z == 1u ? mix(1.0, t.a, pc.tint.a) : 1.0;
  if (alpha < 0.02) discard;
  outColor = vec4(tex * pc.tint.rgb * light, alpha);
}
