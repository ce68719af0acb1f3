// FAPs from 68 landmarks: the head's pose and its expression fitted in the
// rig's own FAP space. The model is the rig's feature points (the FDPs the
// landmarks stand for, landmarks/auto_place.h), moved by deformPoint exactly
// as the player moves them, seen through a pinhole camera. Levenberg-Marquardt
// over head rotation (FAPs 48-50), translation and the expression FAPs below,
// with a prior pulling each FAP towards neutral and bounds on its range.
#pragma once

#include "animation/animation_rig.h"
#include "head/generic_head.h"

#include <array>
#include <vector>

namespace facestyler {

using Landmarks68 = std::array<glm::vec2, 68>;

struct TrackCamera {
  float focalPx = 500.0f;            // pixels
  glm::vec2 centre{320.0f, 240.0f};  // principal point, pixels
};

struct FittedFace {
  FapValues faps{};             // 48-50 and the expression FAPs; the rest 0
  glm::vec3 translation{0.0f};  // camera space (x right, y down, z ahead), metres
  float rmsError = 0.0f;        // landmark reprojection, in inter-ocular distances
  float mouthError = 0.0f;      // the same over the mouth's points alone
  bool converged = false;
};

// The expression FAPs the fit moves (jaw, lips, lip corners, eyelids, brows).
const std::vector<int>& fittedExpressionFaps();

// An eye's opening: the lids' gap over the corners' distance (landmarks
// first..first+5: 36 for the image's left eye, the person's right; 42 the other).
float eyeOpening(const Landmarks68& landmarks, int first);
// The opening as the eye would show it facing the camera, under `face`'s pose.
float facingOpening(float opening, const FittedFace& face);

class FapFitter {
public:
  FapFitter(const GenericHead& head, const AnimationRig& rig);

  // The person's resting face: per model point, an offset in model space
  // (the landmarks' neutral shape minus the rig's), learnt from the video.
  void setNeutralOffsets(const std::vector<glm::vec3>& offsets);
  const std::vector<glm::vec3>& neutralOffsets() const { return offsets_; }
  // The person's open and shut eyes (eyeOpening of the left, then the right
  // eye): the upper lids' FAPs are their closure between these.
  void setNeutralEyeOpening(float left, float right, float leftShut, float rightShut);
  size_t pointCount() const { return points_.size(); }

  // Fits one frame, starting from `start` (the previous frame's fit) or, when
  // `start` is null, from the landmarks' box. `rigidOnly` fits the pose alone.
  FittedFace fit(const Landmarks68& landmarks, const TrackCamera& camera, const FittedFace* start,
                 bool rigidOnly = false) const;

  // What the fitted face's points miss by, in model space, per model point:
  // the closest point on each landmark's ray minus the model point, turned
  // back into the head's frame (the neutral offsets are medians of these).
  std::vector<glm::vec3> modelResiduals(const Landmarks68& landmarks, const TrackCamera& camera,
                                        const FittedFace& face) const;

  // Pixel positions of the model's points under `face` (tests, overlays).
  std::vector<glm::vec2> project(const FittedFace& face, const TrackCamera& camera) const;
  // The landmarks' average per model point, in the same order.
  std::vector<glm::vec2> observed(const Landmarks68& landmarks) const;

private:
  struct Point {
    glm::vec3 rest{0.0f};
    shader_abi::VertexInfluences influences{};
    std::vector<int> landmarks;
    float weight = 1.0f;       // in the expression's fit
    float rigidWeight = 0.0f;  // in the pose's fit
    bool mouth = false;
  };
  enum class Stage { Rigid, All };
  const AnimationRig& rig_;
  std::vector<Point> points_;
  std::vector<glm::vec3> offsets_;
  float interocularModel_ = 0.06f;
  float neutralOpening_[2] = {0.3f, 0.3f};
  float shutOpening_[2] = {0.1f, 0.1f};

  glm::vec2 projectPoint(size_t i, const FapValues& values, const glm::vec3& t, const TrackCamera& camera) const;
  FittedFace initialFace(const std::vector<glm::vec2>& target, float iod, const TrackCamera& camera) const;
  double solve(const std::vector<glm::vec2>& target, float iod, const TrackCamera& camera, FittedFace& face, bool pose,
               bool expression, Stage stage) const;
};

}  // namespace facestyler
