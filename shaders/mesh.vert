#version 460
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"

layout(push_constant) uniform Push { MeshPush pc; };

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

layout(location = 0) out vec3 outNormal;
layout(location = 1) out vec2 outUv;

void main() {
  gl_Position = pc.mvp * vec4(inPosition, 1.0);
  outNormal = inNormal;
  outUv = inUv;
}
