// A full-body avatar around the photographed head: the generic body
// (MakeHuman's, head/generic_head.h) with a skeleton under Mixamo / Ready
// Player Me bone names, skinned, stood in a T-pose, coloured from the photo.
//
// Skeleton (docs/guide/export.md, "The avatar's body"): Hips > Spine > Spine1 > Spine2 >
// Neck > Head > HeadTop_End, LeftEye, RightEye; Spine2 > LeftShoulder >
// LeftArm > LeftForeArm > LeftHand > LeftHand{Thumb,Index,Middle,Ring,Pinky}1..4;
// Hips > LeftUpLeg > LeftLeg > LeftFoot > LeftToeBase > LeftToe_End; the same
// on the right. Rest rotations are identity: each joint is a translation from
// its parent, in metres, +y up, the body facing +z.
//
// Joints come from the body's geometry: the trunk's and the legs' at
// anthropometric heights (Drillis and Contini's fractions of the standing
// height) through the centroid of the mesh's cross-section there; the arms'
// along each arm's geodesic distance from its root at the shoulder (the
// shoulder, the elbow at 0.42 and the wrist at 0.75 of the way to the
// fingertips); the fingers' from the five fingertips (the hand's geodesic
// maxima, the shortest reach the thumb) back along the surface to the palm.
//
// Skinning weights: each vertex's nearest bone segments (a bone runs from its
// joint to its child), weighted by the inverse fourth power of the distance,
// among the bones of its own part (trunk, each arm, each leg) and the joint
// where that part hangs; three rounds of averaging with the mesh neighbours;
// the four largest kept. The head's meshes turn with Head by the rig's head
// weight (the neck fades to Neck towards its cut), the eyes with the eye joints.
#pragma once

#include "animation/animation_rig.h"
#include "head/generic_head.h"
#include "image/image.h"
#include "mesh/triangle_mesh.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace facestyler {

struct BodyJoint {
  std::string name;
  int parent = -1;
  glm::vec3 position{0.0f};  // the T-pose's, in the model's space
};

struct SkinnedMesh {
  TriangleMesh mesh;
  std::vector<glm::u8vec4> joints;
  std::vector<glm::vec4> weights;
  std::vector<glm::vec3> colours;  // per vertex (linear 0..1); empty where the mesh is textured
};

struct AvatarBody {
  std::vector<BodyJoint> joints;
  SkinnedMesh body;  // arms, hands, hips, legs, feet: vertex colours
  SkinnedMesh bust;  // the head's bust, skinned and stood as the body is (textured from the photo)
  int hips = -1, neck = -1, head = -1, leftEye = -1, rightEye = -1;
  int joint(const std::string& name) const;  // -1 if none
};

// The body for a head whose bust (HeadAssets::bust) and bust map are given.
// Clothes take the colour of the bust map's lowest band (the chest), hands
// the neck's skin; legs and shoes are plain.
AvatarBody buildAvatarBody(const GenericBody& generic, const TriangleMesh& bust, const Image8& bustMap,
                           const AnimationRig& rig);

}  // namespace facestyler
