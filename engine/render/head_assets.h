// What a reconstructed head is made of, ready to display: skin with its face
// map, hair with its map, two eyeballs with the eye texture.
#pragma once

#include "image/image.h"
#include "mesh/triangle_mesh.h"

#include <optional>

namespace facestyler {

struct HeadAssets {
  TriangleMesh skin;  // uv = face-map coordinates (u may pass 1 across the seam)
  Image8 faceMap;
  std::optional<TriangleMesh> hair;
  Image8 hairMap;
  TriangleMesh leftEye, rightEye;
  Image8 eyeTexture;
  std::optional<TriangleMesh> mouth;  // teeth, cavity, tongue (buildMouthInterior), uv = mouthMap
  Image8 mouthMap;
};

}  // namespace facestyler
