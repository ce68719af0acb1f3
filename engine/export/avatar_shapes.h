// The head's shapes under the names today's avatar tools use, each a
// documented combination of the head's own FAPs (docs/guide/export.md, "Avatar shapes"):
//
//  - Apple's 52 ARKit blendshapes (eyeBlinkLeft ... tongueOut). "Left" is the
//    person's left, as in MPEG-4's "l" FAPs and in ARKit's face anchor.
//  - The 15 Oculus (OVRLipSync) visemes: viseme_sil is the neutral face, the
//    others are MPEG-4's 14 visemes (PP = p/b/m ... U = u), one to one.
//  - The extras avatar players expect: mouthOpen, mouthSmile, eyesClosed,
//    eyesLookUp, eyesLookDown.
//
// A shape is FAP values (the skin and the mouth interior deform by them, as
// the engine plays them) and an eyeball turn (the eyes' own targets). A FAP
// stream becomes ARKit weight curves by fitting each frame's deformation with
// the ARKit shapes (ArkitFit): bounded least squares over the skin's and the
// mouth's vertices, the eyes' looks read from FAPs 23-26.
#pragma once

#include "animation/animation_rig.h"
#include "fap/fap_file.h"
#include "fap/high_level.h"
#include "head/generic_head.h"

#include <filesystem>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace facestyler {

enum class MorphSet { Mpeg4, Arkit, All };

// "mpeg4", "arkit" or "all"; anything else is refused, naming the sets.
MorphSet morphSetFromName(std::string_view name);

struct AvatarShape {
  std::string name;
  FapValues faps{};
  // Eyeball turns in radians (positive yaw: to the person's left; positive
  // pitch: down), for the left and the right eye.
  float leftYaw = 0, leftPitch = 0, rightYaw = 0, rightPitch = 0;
  bool turnsEyes() const { return leftYaw != 0 || leftPitch != 0 || rightYaw != 0 || rightPitch != 0; }
};

// The 52 ARKit shapes, in Apple's order, then the 15 Oculus visemes, then the
// five extras: 72 shapes.
const std::vector<AvatarShape>& avatarShapes();
inline constexpr size_t kArkitShapeCount = 52;

// The largest eye turn an ARKit look shape stands for (eyeLookOutLeft = 1).
inline constexpr float kArkitEyeLook = 0.4363323f;  // 25 degrees

// A frame's ARKit weights (52, in avatarShapes() order, each 0..1) from its
// FAP values: the skin's and the mouth's motion fitted by the ARKit shapes
// with their arcs' correctives (the jaw's and the lids' turns), in the FAPs'
// first-order motions.
class ArkitFit {
public:
  ArkitFit(const GenericHead& head, const AnimationRig& rig);
  // `from`: a start for the solver (the previous frame's weights: a stream's
  // frames are alike, so it converges in fewer steps); the answer is the same.
  std::vector<float> weights(const FapValues& values, const std::vector<float>* from = nullptr) const;

  // The 52 shapes' motion at `weights` added up, as a glTF reader applies
  // morph targets, without the arcs' correctives (the skin's vertices, then
  // the mouth's): what a reader that drives the 52 alone shows.
  std::vector<glm::vec3> blend(const std::vector<float>& weights) const;
  // The engine's motion for `values` at the same vertices, the head's turn
  // (FAPs 48-50) left out: a reader turns the head by its joints.
  std::vector<glm::vec3> engine(const FapValues& values) const;

private:
  const GenericHead& head_;
  const AnimationRig& rig_;
  std::vector<glm::vec3> rest_;  // skin, then mouth
  mutable std::once_flag offsetsOnce_;
  mutable std::vector<std::vector<glm::vec3>> offsets_;  // per ARKit shape, made by the first blend()
  std::vector<double> gram_;                             // the FAPs' first-order motions' Gram matrix (68 x 68)
  std::vector<double> shapeGram_;                        // the shapes' FAPs times gram_ (52 x 68)
  std::vector<double> normal_;                           // the shapes' first-order motions' Gram matrix (52 x 52)
  static constexpr float kDifferenceStep = 1.0f;
};

// A FAP stream's ARKit weights, a row a frame, written atomically: .csv
// (a header "frame,time,eyeBlinkLeft,...", then one row a frame) or .json
// ({"fps", "names", "frames": [[...], ...]}).
void writeArkitCurves(const std::filesystem::path& out, const FapStream& stream, const ArkitFit& fit);

}  // namespace facestyler
