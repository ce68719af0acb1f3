#version 460
#extension GL_GOOGLE_include_directive : require
#include "shader_abi.h"
#include "sh_light.h"
// The talking head, deformed on the GPU by the frame's 68 FAP values: skin by
// its per-vertex FAP influences (translations and rotations: jaw, eyelids),
// eyeballs turning about their centres, everything (the neck in part) turning
// with the head about 7.1.

layout(push_constant) uniform Push { AnimatedPush pc; };
layout(set = 1, binding = 0, std140) uniform Rig { RigUniforms rig; };
layout(set = 1, binding = 1, std140) uniform Frame { FrameUniforms frame; };
layout(set = 1, binding = 2, std430) readonly buffer Influences { VertexInfluences influences[]; };

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 0) out vec3 outLightFront;  // the scene's light at the normal, and at its opposite
layout(location = 1) out vec2 outUv;
layout(location = 2) out vec3 outLightBack;

float fapValue(uint n) { return frame.fap[(n - 1u) / 4u][(n - 1u) % 4u]; }

vec3 rotateAbout(vec3 v, vec3 axis, float angle) {
  float c = cos(angle), s = sin(angle);
  return v * c + cross(axis, v) * s + axis * dot(axis, v) * (1.0 - c);
}

// Rz(roll) * Ry(yaw) * Rx(pitch), written out: six sines and cosines per vertex.
mat3 eulerRotation(float pitch, float yaw, float roll) {
  float cx = cos(pitch), sx = sin(pitch), cy = cos(yaw), sy = sin(yaw), cz = cos(roll), sz = sin(roll);
  mat3 rx = mat3(1, 0, 0, 0, cx, sx, 0, -sx, cx);
  mat3 ry = mat3(cy, 0, -sy, 0, 1, 0, sy, 0, cy);
  mat3 rz = mat3(cz, sz, 0, -sz, cz, 0, 0, 0, 1);
  return rz * ry * rx;
}

mat3 headRotation(float weight) {
  const float au = FS_ANGLE_UNIT;
  return eulerRotation(fapValue(48u) * au * weight, fapValue(49u) * au * weight, fapValue(50u) * au * weight);
}

void main() {
  vec3 p = inPosition;
  vec3 n = inNormal;
  float headWeight = 1.0;
  if (pc.part.x == FS_PART_SKIN || pc.part.x == FS_PART_MOUTH) {
    VertexInfluences inf = influences[pc.part.y + uint(gl_VertexIndex)];
    vec3 moved = vec3(0.0);
    for (int k = 0; k < 8; ++k) {
      uint f = inf.fap[k / 4][k % 4];
      float w = inf.weight[k / 4][k % 4];
      if (f == 0u) break;  // influences are packed from the first: the rest are empty
      FapRule r = rig.rules[f - 1u];
      float amount = fapValue(f) * w * r.pivot.w;
      if (r.direction.w == FS_RULE_TRANSLATE) {
        moved += r.direction.xyz * amount;
      } else if (r.direction.w == FS_RULE_ROTATE) {
        moved += rotateAbout(p - r.pivot.xyz, r.direction.xyz, amount) - (p - r.pivot.xyz);
      }
    }
    p += moved;
    headWeight = inf.extra.x;
  } else if (pc.part.x == FS_PART_BUST) {
    headWeight = 0.0;
  } else if (pc.part.x == FS_PART_LEFT_EYE || pc.part.x == FS_PART_RIGHT_EYE) {
    bool left = pc.part.x == FS_PART_LEFT_EYE;
    vec4 eye = left ? rig.leftEye : rig.rightEye;
    const float au = FS_ANGLE_UNIT;
    mat3 turn = eulerRotation(fapValue(left ? 25u : 26u) * au, fapValue(left ? 23u : 24u) * au, 0.0);
    p = eye.xyz + turn * (p - eye.xyz) + vec3(0, 0, fapValue(left ? 27u : 28u) * eye.w);
    n = turn * n;
  }
  mat3 head = headRotation(headWeight);
  p = rig.headPivot.xyz + head * (p - rig.headPivot.xyz);
  n = head * n;
  gl_Position = pc.viewProj * vec4(p, 1.0);
  // The light per vertex (it varies slowly over a surface; lavapipe shades
  // each fragment on the CPU): world space, so it stays as the head turns.
  // Where the photograph's fit was never seen (the back of the head) it may
  // run far: kept within what a lit surface shows.
  vec3 un = normalize(n);
  outLightFront = clamp(shIrradiance(frame.light, un), vec3(0.05), vec3(1.6));
  outLightBack = clamp(shIrradiance(frame.light, -un), vec3(0.05), vec3(1.6));
  outUv = inUv;
}
