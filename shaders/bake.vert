#version 460
// The head unrolled onto its cylinder: x = angle, y = height, depth = how far
// inside the outermost surface (the nose tip is nearest, so it wins). Each
// vertex carries its texture coordinate in, and normalised weight for, every
// view the draw samples (bake_geometry.h); orthographic projection is affine,
// so interpolating the coordinates across a triangle is exact.
layout(location = 0) in vec4 inCylinder;  // u, v in [0, 1] (u may pass 1 at the seam), depth, coverage
layout(location = 1) in vec4 inUv[4];     // views (0, 1), (2, 3), (4, 5), (6, 7)
layout(location = 5) in vec4 inWeight[2]; // views 0-3, 4-7
layout(location = 7) in vec4 inNormal;    // model space
layout(location = 0) out vec4 outUv[4];
layout(location = 4) out vec4 outWeight[2];
layout(location = 6) out float outCoverage;
layout(location = 7) out vec3 outNormal;
void main() {
  outUv = inUv;
  outNormal = inNormal.xyz;
  outWeight = inWeight;
  outCoverage = inCylinder.w;
  gl_Position = vec4(inCylinder.x * 2.0 - 1.0, inCylinder.y * 2.0 - 1.0, inCylinder.z, 1.0);
}
