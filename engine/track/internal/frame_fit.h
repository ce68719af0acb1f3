// What the offline track (trackVideo) and the live one (LiveTracker) do alike
// with one frame: the camera a source is seen through, the face found and
// fitted (or lost), the person's resting face from frames of it, the gaze's
// angle from a pupil's offset.
#pragma once

#include "track/internal/face_tracker.h"
#include "track/video_track.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace facestyler::track_internal {

inline constexpr float kDefaultFocalHeights = 1.2f;  // a webcam's ~60 degrees across
inline constexpr float kLostFitError = 0.2f;  // a rigid fit off by a fifth of the eyes' distance explains nothing

TrackCamera cameraFor(const VideoSourceInfo& source, std::optional<float> focalHeights);

// The face in `grey` found (`tracker`), fitted from `last` (or afresh where
// that explains nothing) — the pose alone when `rigidOnly` — and its pupils;
// a fit that still explains nothing counts as lost. `last` follows the face.
TrackedFrame fitFrame(FaceTracker& tracker, const FapFitter& fitter, const GreyImage& grey, const TrackCamera& camera,
                      std::optional<FittedFace>& last, bool rigidOnly, bool gaze, const std::string& source);

// Per model point, the median of what the fits of these frames miss by (the
// person's resting face against the rig's).
std::vector<glm::vec3> medianResiduals(const FapFitter& fitter, const TrackCamera& camera,
                                       const std::vector<std::pair<const Landmarks68*, const FittedFace*>>& frames);

// An eyeball's turn (AU) from its pupil's offset in eye widths.
float gazeAngle(float offset);

}  // namespace facestyler::track_internal
