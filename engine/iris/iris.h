// The iris texture (thesis 4.5): cut out of the left eye of the front photo
// around the pupil (3.5), its diameter the eyelid distance IRISD0 (3.1-3.3);
// what the eyelids hide (outside the opening 3.7 / 3.1 / 3.11 / 3.3) is filled
// by rotational symmetry, from visible iris at the same radius.
#pragma once

#include "projection/view_projection.h"
#include "fdp/feature_point_set.h"
#include "image/image.h"

namespace facestyler {

struct IrisResult {
  Image8 iris;               // size x size, the iris disc filling the square
  double visibleFraction = 0.0;  // of the disc, seen in the photo
};

IrisResult extractIris(const Image8& frontPhoto, const ViewProjection& front, const FeaturePointSet& points,
                       int size = 256);

}  // namespace facestyler
