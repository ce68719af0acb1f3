#version 460
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"
// The hair shell's soft edges, blended last (animated_shading.h).
#define FS_SOFT_EDGE
#include "animated_shading.h"
