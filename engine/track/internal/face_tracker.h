// One face followed through a video's frames: dlib's detector on the first
// frame and whenever the face is lost; between those, the 68 landmarks are
// placed in a box carried over from the last frame's landmarks, so the
// detector does not run on every frame. A check near the face every few
// frames catches a track that drifted off it. The face chosen on the first
// frame (the largest, or --face N counted left to right) is the one followed:
// found again, it is the face nearest where it was last seen.
#pragma once

#include "landmarks/face_landmarks.h"
#include "track/fap_fit.h"

#include <optional>

namespace facestyler {

struct TrackerOptions {
  std::optional<int> face;  // 1-based, left to right on the first frame with faces
  int checkEvery = 6;       // frames between checks near the face
};

struct TrackedFace {
  bool found = false;
  bool detected = false;    // the detector ran on the whole frame this time
  bool foundAgain = false;  // found after being lost
  Landmarks68 points{};
  glm::vec4 box{0.0f};
  int faces = 0;  // faces the last whole-frame detection saw
};

class FaceTracker {
public:
  FaceTracker(LandmarkModel& model, const TrackerOptions& options);

  // Throws Error(InvalidInput) when --face N asks for more faces than the
  // first frame with faces holds (the message names `source`).
  TrackedFace next(const GreyImage& frame, const std::string& source);
  // The caller saw the landmarks fail (a fit that explains nothing): the next
  // frame starts from the detector.
  void markLost();
  int detections() const { return detections_; }

private:
  LandmarkModel& model_;
  TrackerOptions options_;
  bool tracking_ = false, everFound_ = false;
  glm::vec4 lastBox_{0.0f};  // the detector-style box of the last landmarks
  glm::vec4 boxFromLandmarks_{0.0f, 0.0f, 1.0f,
                              1.0f};  // detector box vs the landmarks' extent: offset x, y; scale w, h
  Landmarks68 last_{};
  int sinceCheck_ = 0, failedChecks_ = 0, detections_ = 0;
  int firstFaces_ = 0;  // faces on the first frame with any

  glm::vec4 boxOf(const Landmarks68& points) const;
  void learnBox(const glm::vec4& detectorBox, const Landmarks68& points);
  std::optional<DetectedFace> acquire(const GreyImage& frame, const std::string& source, int& faces);
};

}  // namespace facestyler
