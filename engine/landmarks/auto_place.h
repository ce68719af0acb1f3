// From 68 landmarks on a front photo to a full FDP set: the landmarks give
// the x, y of the FDPs they cover (through the front view's alignment, which
// is fitted to them); depth and what they do not give (outer eyelids, cheeks,
// ears, skull) come from the generic head, deformed to follow them.
#pragma once

#include "calibration/calibrate.h"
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
  View front;               // cameraPos +z, image alignment fitted to the landmarks
  FeaturePointSet points;   // all 84 face points (hair left empty)
};

AutoPlacement placeFromLandmarks(const GenericHead& generic, const FaceLandmarks& landmarks, int imageWidth,
                                 int imageHeight);

}  // namespace facestyler
