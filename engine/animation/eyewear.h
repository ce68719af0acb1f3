// Glasses painted on the skin: the face map holds the photograph's frames, on
// the very skin the eyelids pull, so a blink would bend them. Found in the
// face map around each eye (a dark rim on most rays out from the pupil, at a
// distance that changes smoothly round the eye), the eyelids are confined to
// what lies inside the rims: a lid vertex on or beyond a rim does not move.
#pragma once

#include "animation/animation_rig.h"
#include "head/generic_head.h"
#include "image/image.h"
#include "mesh/triangle_mesh.h"

#include <array>
#include <vector>

namespace facestyler {

struct EyeRim {
  bool found = false;
  glm::vec2 centre{0.0f};    // the pupil, in face-map uv
  std::vector<float> inner;  // per ray (kRimRays, from +u anticlockwise): the rim's inner edge, uv distance
};

struct Eyewear {
  std::array<EyeRim, 2> eyes;  // the person's left, right
  bool found() const { return eyes[0].found && eyes[1].found; }
};

inline constexpr int kRimRays = 36;

// `skin`: the head's skin with face-map uvs (its first vertices the head's),
// `faceMap`: what it shows.
Eyewear detectEyewear(const Image8& faceMap, const TriangleMesh& skin, const GenericHead& head);

// The eyelid FAPs (19-22) no longer move the skin on or beyond a rim (fading
// over the last tenth inside it). Returns the vertices held still.
size_t holdEyewearStill(AnimationRig& rig, const Eyewear& eyewear, const TriangleMesh& skin);

}  // namespace facestyler
