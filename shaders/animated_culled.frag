#version 460
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"
// The head's parts drawn with back faces culled (animated_shading.h).
#define FS_ONE_SIDED
#include "animated_shading.h"
