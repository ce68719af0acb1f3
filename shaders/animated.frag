#version 460
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"
#include "sh_light.h"
// Textured (or smooth-shaded) head: the albedo times the scene's light at the
// world-space normal (spherical harmonics: the photograph's own, a studio's,
// or flat), so the light stays with the world as the head turns.
layout(push_constant) uniform Push { AnimatedPush pc; };
layout(set = 0, binding = 0) uniform sampler2D albedo;
layout(set = 1, binding = 1, std140) uniform Frame { FrameUniforms frame; };
layout(location = 0) in vec3 inNormal;
layout(location = 1) in vec2 inUv;
layout(location = 0) out vec4 outColor;
void main() {
  vec3 n = normalize(inNormal);
  if (!gl_FrontFacing) n = -n;  // two-sided parts (lids, hair, mouth) are seen from inside too
  // Where the photograph's light was never seen (the back of the head), its fit
  // may run far: kept within what a lit surface shows.
  vec3 light = clamp(shIrradiance(frame.light, n), vec3(0.05), vec3(1.6));
  vec4 t = texture(albedo, inUv);
  vec3 tex = mix(vec3(1.0), t.rgb, pc.tint.a);
  // part.z = 1: the map's alpha is the surface's opacity (the hair shell's soft edges).
  float alpha = pc.part.z == 1u ? mix(1.0, t.a, pc.tint.a) : 1.0;
  if (alpha < 0.02) discard;
  outColor = vec4(tex * pc.tint.rgb * light, alpha);
}
