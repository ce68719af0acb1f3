// The pupil in the eye's opening, for gaze: the darkest part of the opening
// the six eye landmarks outline (iris and pupil are the darkest of the eye).
#pragma once

#include "landmarks/face_landmarks.h"
#include "track/fap_fit.h"

#include <optional>

namespace facestyler {

struct EyeLook {
  float across = 0.5f;   // along the corner-to-corner line: 0 at the first corner, 1 at the second
  float down = 0.0f;     // below that line, in eye widths
  float opening = 0.0f;  // the lids' gap over the eye's width
};

// The eye outlined by landmarks first..first+5 (36 for the image's left
// eye, 42 for the right). Empty when the eye is shut or too small to tell.
std::optional<EyeLook> findPupil(const GreyImage& frame, const Landmarks68& landmarks, int first);

}  // namespace facestyler
