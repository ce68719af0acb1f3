// The talking head as glTF 2.0 (.glb, or .gltf + .bin): skin, mouth, hair and
// eyes with normals, uvs and metallic-roughness materials, the maps embedded;
// morph targets for the FAPs (export/internal/head_morphs.h) and under the
// avatar tools' names (export/avatar_shapes.h); a skeleton for what
// turns whole (the head about 7.1, the eyes about their centres); and, from a
// FAP stream, an animation of morph weights and joint rotations.
//
// Skeleton: "neck" (the root, at the origin) holds head_0 ... head_8, all at
// the head pivot; head_k is the head turned by k/8 of the frame's rotation
// (FAPs 48-50), and a vertex turning with weight w (the neck fades from 1 to 0
// towards its cut) is skinned to the two joints either side of 8w: the
// engine's rotation by w x angle, to within r angle^2 / 512. head_8 holds
// eye_left and eye_right at the eyeballs' centres (FAPs 23-28).
#pragma once

#include "animation/animation_rig.h"
#include "export/avatar_body.h"
#include "export/avatar_shapes.h"
#include "fap/fap_file.h"
#include "head/generic_head.h"
#include "render/head_assets.h"

#include <filesystem>
#include <string>
#include <vector>

namespace facestyler {

struct GltfExportOptions {
  std::string textureFormat = "png";  // or "jpeg" (the hair map stays PNG: it needs its alpha)
  uint32_t textureSize = 0;           // 0: the maps as baked; else their largest side at most this
  // PNG files of assets.faceMap and assets.hairMap (HeadBuild keeps them):
  // embedded as they are when that map goes out as PNG at its own size, which
  // saves encoding it again.
  const std::vector<std::byte>* faceMapPng = nullptr;
  const std::vector<std::byte>* hairMapPng = nullptr;
  // Which morph targets the head meshes carry: MPEG-4's (the FAPs, visemes,
  // expressions), the avatar shapes (ARKit, Oculus visemes, extras), or both.
  // An animation drives the FAP targets where they are there, else the ARKit
  // shapes fitted to each frame (ArkitFit); the eyes turn by their joints.
  MorphSet morphs = MorphSet::All;
  const FapStream* animation = nullptr;
  // A full-body avatar (export/avatar_body.h): its skeleton replaces the head's
  // (the head turns as its Head joint, the neck blended to Neck), its bust and
  // body go with the head.
  const AvatarBody* body = nullptr;
  std::string animationName = "fap";
};

struct GltfExportReport {
  size_t meshes = 0, vertices = 0, skinTargets = 0, mouthTargets = 0, eyeTargets = 0, joints = 0, frames = 0, bytes = 0;
};

// The number of head_k joints beyond head_0.
inline constexpr int kHeadTurnSteps = 8;

// Writes `out` (.glb or .gltf; with .gltf a .bin of the same stem beside it),
// atomically.
GltfExportReport exportHeadGltf(const GenericHead& head, const HeadAssets& assets, const AnimationRig& rig,
                                const GltfExportOptions& options, const std::filesystem::path& out);

}  // namespace facestyler
