// Side photographs aligned from their profile silhouette: the view is scaled
// so the top of the hair (from the front's silhouette) is as far above the
// tip of the nose as in the side's (a side photo framed closer or farther
// than the front), then
// moved in the image plane so the head's profile meets the person's — the tip
// of the nose (the silhouette's most forward point in the face's rows) on the
// nose, the top of the hair (the head's top plus the hair's thickness over
// the skull) on the top of the silhouette — at the roll (the photograph turned
// in its plane) where the face's profile, eyes to chin, meets the silhouette's.
#pragma once

#include "head/generic_head.h"
#include "image/image.h"
#include "project/project.h"

#include <optional>

namespace facestyler {

struct ProfileAlignment {
  View view;                    // the aligned view
  glm::vec2 shiftPixels{0.0f};  // how far the head's projection moved (after the scale)
  float scale = 1.0f;           // how much larger the head is in the photo than the view had it
  float roll = 0.0f;            // degrees the photograph was found turned in its plane (added to imageRotate)
  bool aligned = false;         // false: the silhouette gave no usable profile (the view is unchanged)
};

// `view` is a side view (camera along +-x) with an initial alignment;
// `mask` the side photograph's person mask; `head` the calibrated head;
// `hairTopY` the height of the top of the person's silhouette in the front
// view (silhouetteTopHeight), which every level view sees at the same height.
// Without it the view keeps its scale (as in one sitting) and the top of the
// hair is the generic thickness over the skull (11.5 above 11.4).
// `maxRoll`: the most the photograph may be turned from the view's roll
// (degrees; 0 keeps the view's).
ProfileAlignment alignProfile(const View& view, const Image8& mask, const GenericHead& head,
                              std::optional<float> hairTopY = std::nullopt, float maxRoll = 15.0f);

// The height (model y) of the top of the person's silhouette in a front
// view's mask, at the depth of the top of the skull; none without a person
// above the head.
std::optional<float> silhouetteTopHeight(const View& front, const Image8& mask, const GenericHead& head);

}  // namespace facestyler
