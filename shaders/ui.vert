#version 460
// Dear ImGui's vertices (pixel position, uv, sRGB colour) to clip space.
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"

layout(push_constant) uniform Push { UiPush pc; };
layout(location = 0) in vec2 inPos;
layout(location = 1) in vec2 inUv;
layout(location = 2) in vec4 inColor;
layout(location = 0) out vec4 outColor;
layout(location = 1) out vec2 outUv;

vec3 linearFromSrgb(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

void main() {
  outColor = pc.options.x > 0.5 ? vec4(linearFromSrgb(inColor.rgb), inColor.a) : inColor;
  outUv = inUv;
  gl_Position = vec4(inPos * pc.scale + pc.translate, 0.0, 1.0);
}
