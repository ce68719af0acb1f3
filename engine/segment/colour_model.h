// A few colours that stand for a part of a photograph (k-means in L*a*b*):
// the background around the person (where the person mask is not), and the
// clothes under the chin. The bust's bake keeps what is nearer the clothes
// than the background.
#pragma once

#include "head/generic_head.h"
#include "image/image.h"
#include "projection/view_projection.h"

#include <glm/glm.hpp>

#include <vector>

namespace facestyler {

struct ColourModel {
  std::vector<glm::vec3> centres;  // L*a*b*
  bool empty() const { return centres.empty(); }
  // CIEDE2000 difference to the nearest centre (a large number when empty).
  float distance(const glm::vec3& lab) const;
};

// The background beside and below the head: pixels the mask leaves out
// (`photo` masked: alpha = person), within two head widths of the face.
ColourModel backgroundColours(const Image8& photo, const ViewProjection& view, const GenericHead& calibrated);
// The clothes: pixels from a third of the face's height under the chin down,
// within half a face width of its middle.
ColourModel clothesColours(const Image8& photo, const ViewProjection& view, const GenericHead& calibrated);

}  // namespace facestyler
