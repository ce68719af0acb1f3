// Hair from the photograph: the 101 hair points moved so the hair mesh's
// outline in the front view meets the person's outline in its mask (volume at
// the sides, height on top), where the outline lies above the ears. Each
// point's offset from the skull's centre is scaled in the image plane by the
// ratio of the mask's outline to the hair's outline in its direction
// (smoothed over directions); the depth follows with the mean ratio. No point
// goes inside the skin.
#pragma once

#include "projection/view_projection.h"
#include "fdp/feature_points.h"
#include "fdp/feature_point_set.h"
#include "head/generic_head.h"
#include "image/image.h"

#include <array>

namespace facestyler {

struct HairFit {
  std::array<glm::vec3, kHairPointCount> points{};
  int directions = 0;  // outline directions the mask decided (of 36 over the upper half)
  float meanScale = 1.0f;
};

// `mask`: a photograph's person mask (person = isPerson), the size of the
// image `view` maps. The front view also scales the hair's depth (along its
// camera) by the outline's mean ratio, a guess no other view checks; a side
// view (`scaleDepth` false) scales only in its image plane — the hair's
// depth front to back and its height — and keeps the width the front set.
HairFit fitHairToSilhouette(const std::array<glm::vec3, kHairPointCount>& points, const GenericHead& head,
                            const ViewProjection& view, const Image8& mask, bool scaleDepth = true);

// The head inside the person's outline: the skull and ear points (10.x,
// 11.2-11.4) that the front view shows over the background are moved, along
// the image towards the skull's centre, until they are 6 mm (at least 3
// pixels: room for the hair) inside the mask, keeping their depth along the
// new ray. Returns how many moved.
// First the whole skull (10.x, 11.2-11.6) shrinks in the image plane about
// its centre, as much as the calibrated skin's outline above the ears passes
// the mask's (at most to 85%); then single points still outside are pulled in.
int pullOutlinePointsInside(FeaturePointSet& points, const GenericHead& calibrated, const ViewProjection& view,
                            const Image8& mask);

// The hair's outline radius (pixels) around `centre` towards `angle` (radians,
// 0 = image right, pi/2 = image up), from the projected hair points; and the
// mask's, marching out from `centre`. Exposed for tests.
float hairOutlineRadius(const std::array<glm::vec2, kHairPointCount>& projected, glm::vec2 centre, float angle);
float maskOutlineRadius(const Image8& mask, glm::vec2 centre, float angle, float start);

}  // namespace facestyler
