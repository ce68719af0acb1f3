// Calibration: deform the generic head so its feature points land on the
// placed ones (RBF on the skin; eyes re-placed rigidly), after checking that
// the placed points make sense.
#pragma once

#include "fdp/feature_point_set.h"
#include "head/generic_head.h"

#include <array>
#include <optional>

namespace facestyler {

struct CalibratedHead {
  GenericHead head;  // skin, eyes and fdp moved; regions and topology as the generic head
  FeaturePointSet points;  // the complete set used (derived points filled in)
};

// Checks `placed` (all 76 user points present, finite, distinct, and in an
// anatomically plausible arrangement); derives teeth and tongue; deforms.
// Throws Error(InvalidInput) naming the offending points.
CalibratedHead calibrate(const GenericHead& generic, const FeaturePointSet& placed);

// The generic head's own points as a set (what an uncalibrated project starts from).
FeaturePointSet featurePointsOf(const GenericHead& head);

// A head's size: the length of its bounding-box diagonal.
float headSize(const GenericHead& head);

}  // namespace facestyler
