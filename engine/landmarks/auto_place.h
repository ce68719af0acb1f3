// From 68 landmarks on a front photo to a full FDP set: the landmarks give
// the x, y of the FDPs they cover (through the front view's alignment, which
// is fitted to them); depth and what they do not give (outer eyelids, cheeks,
// ears, skull) come from the generic head, deformed to follow them.
#pragma once

#include "fdp/feature_point_set.h"
#include "head/generic_head.h"
#include "landmarks/face_landmarks.h"
#include "project/project.h"

#include <vector>

namespace facestyler {

// FDP <- average of these landmark indices.
struct LandmarkMapping {
  FdpId fdp;
  std::vector<int> landmarks;
};
const std::vector<LandmarkMapping>& landmarkToFdp();

struct AutoPlacement {
  View front;               // camera direction, roll and image alignment fitted to the landmarks
  FeaturePointSet points;   // all 84 face points (hair left empty)
  glm::vec3 yawPitchRoll{0.0f};  // the head's pose in the photograph, degrees
  float rmsPixels = 0.0f;        // landmark reprojection error of the rigid fit
};

// The head's pose and the camera from the landmarks: a rigid fit of the
// generic head's FDPs to them (OpenCV solvePnP), for a pinhole camera of
// `focalLength` image heights, or orthographic (then solved at a long focal
// length and flattened). Each landmark's FDP is then moved onto its ray,
// keeping the generic head's depth along it.
// Throws Error(InvalidInput) when no pose explains the landmarks, or the head
// is turned too far for a front view (profile).
AutoPlacement placeFromLandmarks(const GenericHead& generic, const FaceLandmarks& landmarks, int imageWidth,
                                 int imageHeight, std::optional<float> focalLength = {});

}  // namespace facestyler
