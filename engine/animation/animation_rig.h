// Animation rules as data (MPEG-4 FAPs on the calibrated head): for every FAP
// how it moves (direction, unit, pivot), and for every skin vertex which FAPs
// move it and how much (smooth weights inside the FAP's region). The GPU
// applies them each frame (animated.vert); the FAP values are all it needs.
#pragma once

#include "animation/fapu.h"
#include "head/generic_head.h"
#include "fap/high_level.h"
#include "head/mouth.h"
#include "shader_abi.h"

#include <memory>
#include <vector>

namespace facestyler {

struct AnimationRig {
  Fapu fapu;
  shader_abi::RigUniforms uniforms{};
  std::vector<shader_abi::VertexInfluences> influences;  // per skin vertex
  std::shared_ptr<const MouthInterior> mouth;            // the head's, shared with its assets (render/head_assets.h)
  std::vector<shader_abi::VertexInfluences> mouthInfluences;  // per vertex of *mouth

  // Influence weight of FAP `number` on skin vertex `v` (0 if none).
  float weight(size_t v, int number) const;
};

// For each vertex of a displayed skin (the head's skin plus seam duplicates
// with shifted uvs, appended past its vertices): the rig vertex it copies.
std::vector<uint32_t> rigVertexOf(const TriangleMesh& displayedSkin, const AnimationRig& rig);

// Builds the rig for a calibrated head; its neutral pose defines the FAPU.
// `mouth`: the head's mouth interior, built once and shared with its assets
// (HeadAssets::mouthInterior); null: built here.
AnimationRig buildAnimationRig(const GenericHead& head, std::shared_ptr<const MouthInterior> mouth = nullptr);

// The CPU twin of animated.vert for the skin: vertex positions under `values`
// (tests and tools use it to check what the GPU draws).
std::vector<glm::vec3> deformSkin(const GenericHead& head, const AnimationRig& rig, const FapValues& values);
// One point at rest `p` moved by `influences` (a skin vertex's, or a tracker's
// model point given a vertex's influences): what deformSkin does per vertex.
glm::vec3 deformPoint(glm::vec3 p, const shader_abi::VertexInfluences& influences, const AnimationRig& rig,
                      const FapValues& values);
// The same for the mouth interior (teeth, cavity, tongue).
std::vector<glm::vec3> deformMouth(const MouthInterior& mouth, const AnimationRig& rig, const FapValues& values);

}  // namespace facestyler
