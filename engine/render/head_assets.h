// What a reconstructed head is made of, ready to display: skin with its face
// map, hair with its map, two eyeballs with the eye texture.
#pragma once

#include "head/mouth.h"
#include "image/image.h"
#include "mesh/triangle_mesh.h"
#include "project/lighting_file.h"

#include <memory>
#include <optional>

namespace facestyler {

struct GenericHead;
struct CylinderProjection;

struct HeadAssets {
  TriangleMesh skin;  // uv = face-map coordinates (u may pass 1 across the seam)
  // The map the skin shows: albedo (the light divided out) when `light` is the
  // photograph's, or a map with its shading in it (an older bake, a host's
  // map) under a flat light.
  Image8 faceMap;
  ShLight light = ShLight::flat();  // the front photograph's light, attached to the world
  std::optional<TriangleMesh> hair;
  Image8 hairMap;
  bool hairBlended = false;  // the hair map's alpha is the hair's opacity (soft edges), drawn blended over the head
  TriangleMesh leftEye, rightEye;
  Image8 eyeTexture;
  std::optional<TriangleMesh> mouth;  // teeth, cavity, tongue: mouthInterior->mesh, uv = mouthMap
  // Built once per head (buildMouthInterior); the animation rig holds the same one.
  std::shared_ptr<const MouthInterior> mouthInterior;
  Image8 mouthMap;
  // Neck and shoulders joined to the skin's neck ring (head/bust.h), uv = its
  // own cylinder (bustCylinder); the albedo map baked from the photographs.
  std::optional<TriangleMesh> bust;
  Image8 bustMap;
};

// The parts every head has, from its calibrated geometry, assembled one way
// for the bake, the baked head's loader and the C API: the skin with its
// cylinder's uvs, the eyes and their texture (no iris yet), the mouth interior
// derived from the FDPs and its atlas. The face map and the hair are the
// caller's (baked, read from files, or handed over). `mouth`: the head's mouth
// interior when the rig has built it already (null: built here).
HeadAssets headAssetsFor(const GenericHead& calibrated, const CylinderProjection& cylinder,
                         std::shared_ptr<const MouthInterior> mouth = nullptr);

// The cylinder the bust's map is unrolled on (fitted to the joined bust).
CylinderProjection bustCylinder(const TriangleMesh& joinedBust);

}  // namespace facestyler
