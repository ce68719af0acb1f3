#version 460
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"
#include "bake_views.h"
// Blend into a float target: (linear colour, confidence). The first pass of
// up to 8 views writes; later passes add their views' share by blending.
// Used for the small pre-bake that feeds the hole filling, and for the map
// itself when there are more views than one pass takes.
layout(constant_id = 1) const int kFirstPass = 1;
layout(location = 0) out vec4 outAccum;
void main() { outAccum = vec4(blendViews(), kFirstPass == 1 ? confidence() : 0.0); }
