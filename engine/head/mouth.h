// The inside of the mouth, which no photograph shows: upper and lower teeth,
// a cavity and a tongue, placed from the calibrated head's derived FDPs (teeth
// 9.8-9.11, tongue 6.1-6.4) and its lip line, and textured from a small
// procedural atlas (teeth with gums, a dark-red cavity, the tongue). The lower
// teeth, the tongue and the cavity's floor follow the jaw; the tongue FAPs
// (43-47) move the tongue (animation_rig.h).
#pragma once

#include "head/generic_head.h"
#include "image/image.h"
#include "mesh/triangle_mesh.h"

#include <vector>

namespace facestyler {

enum class MouthPart : std::uint8_t { UpperTeeth, LowerTeeth, Cavity, Tongue };

struct MouthInterior {
  TriangleMesh mesh;             // uv = mouthTexture(); drawn two-sided
  std::vector<MouthPart> part;   // per vertex
  std::vector<float> jaw;        // per vertex: how much the jaw (FAP 3, 14, 15) moves it
  std::vector<float> tongueTip;  // per vertex: 1 at the tip (6.1), 0 at the root
};

// Deterministic: the same head gives the same mesh. Built once per head
// (render/head_assets.h) and shared by the assets, the rig and the glTF export.
MouthInterior buildMouthInterior(const GenericHead& head);

// The atlas the mouth mesh is mapped to.
Image8 mouthTexture(int size = 256);

}  // namespace facestyler
