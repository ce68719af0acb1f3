#version 460
// One triangle covering the viewport; uv (0,0) at the top left.
layout(location = 0) out vec2 outUv;
void main() {
  vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
  outUv = vec2(p.x, 1.0 - p.y);  // the scene's viewport has y up
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
