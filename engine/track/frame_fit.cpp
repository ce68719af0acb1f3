#include "track/internal/frame_fit.h"

#include "core/statistics.h"

#include <algorithm>
#include <cmath>

namespace facestyler::track_internal {

namespace {
constexpr float kEyeballRadiusInEyeWidths = 0.42f;  // ~12.5 mm against a ~30 mm opening
}  // namespace

TrackCamera cameraFor(const VideoSourceInfo& source, std::optional<float> focalHeights) {
  return {focalHeights.value_or(kDefaultFocalHeights) * float(source.workHeight),
          glm::vec2(0.5f * float(source.workWidth), 0.5f * float(source.workHeight))};
}

TrackedFrame fitFrame(FaceTracker& tracker, const FapFitter& fitter, const GreyImage& grey, const TrackCamera& camera,
                      std::optional<FittedFace>& last, bool rigidOnly, bool gaze, const std::string& source) {
  TrackedFrame t;
  const TrackedFace face = tracker.next(grey, source);
  t.detected = face.detected;
  t.foundAgain = face.foundAgain;
  if (face.found) {
    FittedFace fit = fitter.fit(face.points, camera, last ? &*last : nullptr, rigidOnly);
    if (last && fit.rmsError > kLostFitError) fit = fitter.fit(face.points, camera, nullptr, rigidOnly);
    if (fit.rmsError > kLostFitError) {
      tracker.markLost();
    } else {
      t.found = true;
      t.landmarks = face.points;
      t.face = fit;
      last = fit;
      if (gaze) {
        t.eyes[0] = findPupil(grey, face.points, 36);
        t.eyes[1] = findPupil(grey, face.points, 42);
      }
    }
  }
  if (!t.found) last.reset();
  return t;
}

std::vector<glm::vec3> medianResiduals(const FapFitter& fitter, const TrackCamera& camera,
                                       const std::vector<std::pair<const Landmarks68*, const FittedFace*>>& frames) {
  std::vector<std::vector<double>> comp(fitter.pointCount() * 3);
  for (const auto& [landmarks, face] : frames) {
    const std::vector<glm::vec3> miss = fitter.modelResiduals(*landmarks, camera, *face);
    for (size_t p = 0; p < miss.size(); ++p)
      for (int c = 0; c < 3; ++c) comp[p * 3 + size_t(c)].push_back(miss[p][c]);
  }
  std::vector<glm::vec3> out(fitter.pointCount(), glm::vec3(0.0f));
  for (size_t p = 0; p < out.size(); ++p)
    for (int c = 0; c < 3; ++c) out[p][c] = float(median(comp[p * 3 + size_t(c)]));
  return out;
}

float gazeAngle(float offset) {
  return std::asin(std::clamp(offset / kEyeballRadiusInEyeWidths, -0.7f, 0.7f)) / Fapu::AU;
}

}  // namespace facestyler::track_internal
