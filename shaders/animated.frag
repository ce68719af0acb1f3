#version 460
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"
// The head's opaque parts (animated_shading.h).
#include "animated_shading.h"
