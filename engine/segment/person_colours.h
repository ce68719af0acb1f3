// The person's own colours, for what no photograph saw: skin from the cheeks
// and the bridge of the nose, hair from the person's pixels above the hairline
// and beside the head. Only pixels a mask marks as surely the person count.
#pragma once

#include "projection/view_projection.h"
#include "head/generic_head.h"
#include "image/image.h"

#include <glm/glm.hpp>

#include <optional>

namespace facestyler {

struct PersonColours {
  std::optional<glm::vec3> skin, hair;  // sRGB, 0-1
};

// `photo` with the mask in its alpha (applyPersonMask), or opaque; `head` calibrated.
PersonColours samplePersonColours(const Image8& photo, const ViewProjection& view, const GenericHead& head);

}  // namespace facestyler
