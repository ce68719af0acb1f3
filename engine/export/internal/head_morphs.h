// The talking head's animation as glTF can carry it: morph targets computed
// from the animation rig (the same rules and influences animated.vert and
// deformSkin apply) and the mapping from a frame's 68 FAP values to their
// weights.
//
//  - A translating FAP f (lips, brows, cheeks, nose, ears, tongue, jaw thrust)
//    moves each vertex by value x weight x unit along its direction: linear,
//    so one target, the motion at value 1024 (one FAPU); weight = value / 1024.
//    Exact.
//  - A rotating FAP (jaw opening 3, eyelids 19-22, tongue roll 47) turns each
//    vertex by weight x angle about its pivot: R(a)d - d = sin a (k x d) +
//    (1 - cos a) k x (k x d), a power series in the FAP's angle. Five targets,
//    f, f^2 ... f^5, hold the series' terms; weights angle, angle^2 ... angle^5
//    (angle = value x the rule's radians per unit). The error is below
//    r angle^6 / 720: under 0.02 mm for the largest lid closure.
//  - The 14 visemes, the 6 expressions at full intensity and a blink are
//    targets too (the rig's deformation at those values), for use by hand in
//    other tools; a FAP animation drives the low-level targets and leaves them at 0.
#pragma once

#include "animation/animation_rig.h"
#include "fap/high_level.h"
#include "mesh/triangle_mesh.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace facestyler {

struct MorphTarget {
  std::string name;
  std::vector<glm::vec3> offsets;  // per vertex
  // How a frame's FAP values set its weight: (value[fap] x scale)^power; none
  // for the viseme, expression and blink targets.
  struct Drive {
    int fap = 0;
    int power = 1;
    float scale = 1.0f;
  };
  std::optional<Drive> drive;
  int avatar = -1;  // its index in avatarShapes(), for an avatar shape
  // An ARKit arc corrective (arkitArcTargets): the drive's term, weighted by
  // arkitArcWeight from the ARKit weights, not from the FAP values.
  bool arkitArc = false;
};

// The targets of a mesh deformed by `influences` (skin or mouth) from rest
// positions `rest`; `deform(values)` is its CPU twin (deformSkin/deformMouth),
// used for the high-level targets. Targets that move nothing are left out.
std::vector<MorphTarget> buildMorphTargets(const std::vector<glm::vec3>& rest,
                                           const std::vector<shader_abi::VertexInfluences>& influences,
                                           const AnimationRig& rig,
                                           const std::function<std::vector<glm::vec3>(const FapValues&)>& deform);

// The avatar shapes (export/avatar_shapes.h) as targets of a mesh deformed by
// `deform`: every one of them, moving or not, so that each head mesh carries
// the whole set under the same names.
std::vector<MorphTarget> avatarTargets(const std::vector<glm::vec3>& rest,
                                       const std::function<std::vector<glm::vec3>(const FapValues&)>& deform);
// The ARKit shapes move the jaw and the lids along straight lines where the
// rig turns them (FAPs 3 and 19-22). Their arcs are put back by correctives:
// for each turning FAP f of the 52 shapes and n = 2..5, a target holding the
// n-th term of f's power series (as the MPEG-4 targets), named
// "arkit_arc_fap<f>_<name>^n", with weight A^n - sum_k w_k a_k^n: a_k is shape
// k's angle for f, A = sum_k w_k a_k the frame's. Blended with the 52 at
// weights w, they give the engine's deformation of the shapes' FAPs summed.
std::vector<int> arkitArcFaps(const AnimationRig& rig);
std::vector<MorphTarget> arkitArcTargets(const std::vector<glm::vec3>& rest,
                                         const std::vector<shader_abi::VertexInfluences>& influences,
                                         const AnimationRig& rig);
float arkitArcWeight(const MorphTarget::Drive& d, const std::vector<float>& arkit);

// The shapes that turn the eyes, as targets of an eyeball turning about `centre`
// (`left`: the person's left eye).
std::vector<MorphTarget> eyeLookTargets(const TriangleMesh& eyeball, glm::vec3 centre, bool left);

// The weights of `targets` for one frame's values.
std::vector<float> morphWeights(const std::vector<MorphTarget>& targets, const FapValues& values);

// The blink target's values: all four eyelids closed.
FapValues blinkFaps();

}  // namespace facestyler
