// Calibration: deform the generic head so its feature points land on the
// placed ones (RBF on the skin; eyes re-placed rigidly), after checking that
// the placed points make sense.
#pragma once

#include "core/error.h"
#include "fdp/feature_point_set.h"
#include "head/generic_head.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace facestyler {

struct CalibratedHead {
  GenericHead head;        // skin, eyes and fdp moved; regions and topology as the generic head
  FeaturePointSet points;  // the complete set used (derived points filled in)
};

// Calibration refused for its feature points (InvalidInput): the message,
// and the points at fault, the one to look at first first (none where the
// fault is the whole set's: a mirrored head, folds). Whoever read the points
// from a file names it, and the first point's line.
class FeaturePointError : public Error {
public:
  FeaturePointError(const std::string& message, std::vector<FdpId> points)
      : Error(ErrorKind::InvalidInput, message), points_(std::move(points)) {}
  const std::vector<FdpId>& points() const { return points_; }

private:
  std::vector<FdpId> points_;
};

// Checks `placed` (all 76 user points present, finite, distinct, and in an
// anatomically plausible arrangement); derives teeth and tongue; deforms.
// Throws FeaturePointError naming the offending points.
CalibratedHead calibrate(const GenericHead& generic, const FeaturePointSet& placed);

// The generic head's own points as a set (what an uncalibrated project starts from).
FeaturePointSet featurePointsOf(const GenericHead& head);

// A head's size: the length of its bounding-box diagonal.
float headSize(const GenericHead& head);

}  // namespace facestyler
