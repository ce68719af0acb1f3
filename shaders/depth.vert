#version 460
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"
// Depth map of one view: the head seen orthographically from its camera.
layout(push_constant) uniform Push { DepthPush pc; };
layout(location = 0) in vec3 inPosition;
void main() { gl_Position = pc.clipFromModel * vec4(inPosition, 1.0); }
