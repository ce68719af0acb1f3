#version 460
// The environment: the blurred, aspect-cropped background, drawn behind the head.
layout(set = 0, binding = 0) uniform sampler2D background;
layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColor;
void main() { outColor = vec4(texture(background, inUv).rgb, 1.0); }
