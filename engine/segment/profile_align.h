// Side photographs aligned from their profile silhouette: the view keeps the
// front's scale (the same camera distance) and is moved in the image plane so
// the head's profile meets the person's — the tip of the nose (the silhouette's
// most forward point in the face's rows) on the nose, the top of the head on
// the top of the silhouette (less the hair's thickness over the skull).
#pragma once

#include "head/generic_head.h"
#include "image/image.h"
#include "project/project.h"

namespace facestyler {

struct ProfileAlignment {
  View view;               // the aligned view
  glm::vec2 shiftPixels{0.0f};  // how far the head's projection moved
  bool aligned = false;    // false: the silhouette gave no usable profile (the view is unchanged)
};

// `view` is a side view (camera along +-x) with an initial alignment;
// `mask` the side photograph's person mask; `head` the calibrated head.
ProfileAlignment alignProfile(const View& view, const Image8& mask, const GenericHead& head);

}  // namespace facestyler
