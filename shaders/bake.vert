#version 460
// The head unrolled onto its cylinder: x = angle, y = height, depth = how far
// inside the outermost surface (the nose tip is nearest, so it wins).
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec3 inCylinder;  // u, v in [0, 1] (u may exceed 1 across the seam), depth in [0, 1]
layout(location = 0) out vec3 outPosition;
layout(location = 1) out vec3 outNormal;
// Later passes test depth EQUAL: the same shader on the same vertices gives the same depth.
void main() {
  outPosition = inPosition;
  outNormal = inNormal;
  gl_Position = vec4(inCylinder.x * 2.0 - 1.0, inCylinder.y * 2.0 - 1.0, inCylinder.z, 1.0);
}
