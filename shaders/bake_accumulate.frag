#version 460
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"
#include "bake_views.h"
// Blend into a float target, premultiplied: (linear colour x confidence,
// confidence), where the confidence is how sure the views are times the share
// of their weight that falls on the person. The first pass of up to 8 views
// writes; later passes add their views' share by blending. Used for the small
// pre-bake that feeds the hole filling, and for the map itself when there are
// more views than one pass takes.
layout(location = 0) out vec4 outAccum;
void main() { outAccum = blendViews() * confidence(); }
