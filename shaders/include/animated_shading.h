// The talking head's fragment: the albedo times the scene's light (spherical
// harmonics: the photograph's own, a studio's, or flat), evaluated per vertex
// in world space (animated.vert), so it stays as the head turns.
// animated.frag is the opaque variant: no discard, so lavapipe tests depth
// before shading and skips what nearer parts hide. animated_soft.frag (the
// hair shell's blended edges) defines FS_SOFT_EDGE: the map's alpha is the
// surface's opacity, and what is nearly clear is discarded.
// animated_culled.frag (back faces culled: skin, bust, the shell's opaque core)
// defines FS_ONE_SIDED: only the light at the normal is read.
layout(push_constant) uniform Push { AnimatedPush pc; };
layout(set = 0, binding = 0) uniform sampler2D albedo;
layout(location = 0) in vec3 inLightFront;
layout(location = 1) in vec2 inUv;
#ifndef FS_ONE_SIDED
layout(location = 2) in vec3 inLightBack;
#endif
layout(location = 0) out vec4 outColor;
void main() {
#ifdef FS_ONE_SIDED
  vec3 light = inLightFront;
#else
  // Two-sided parts (lids, hair, mouth) are seen from inside too: the light at the opposite normal.
  vec3 light = gl_FrontFacing ? inLightFront : inLightBack;
#endif
  vec4 t = texture(albedo, inUv);
  vec3 tex = mix(vec3(1.0), t.rgb, pc.tint.a);
#ifdef FS_SOFT_EDGE
  float alpha = mix(1.0, t.a, pc.tint.a);
  if (alpha < 0.02) discard;
#else
  float alpha = 1.0;
#endif
  outColor = vec4(tex * pc.tint.rgb * light, alpha);
}
