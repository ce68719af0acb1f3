// How the person wears their hair, read from the front photograph: whether
// there is hair at all (a bald scalp reads as skin above the hairline), and
// how far down it reaches at the sides and the back (the lowest row beside
// the face, within the person's outline, whose pixels are the hair's colour:
// short hair ends at the nape, longer hair at the jaw, the neck or the
// shoulders behind), and whether it falls over the ears. A cap reads as hair
// (it is what covers the scalp) and keeps the length of the hair under it.
#pragma once

#include "head/generic_head.h"
#include "image/image.h"
#include "projection/view_projection.h"

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace facestyler {

enum class HairLength { Short, Jaw, Neck, Shoulders };
std::string_view toString(HairLength length);

struct HairStyle {
  bool hair = true;  // false: bald, no hair is drawn over the scalp
  HairLength length = HairLength::Short;
  float bottomY = 0.0f;   // model height the hair reaches at the back (and the sides, below the ears)
  bool overEars = false;  // the hair beside the face comes below the tops of the ears
  std::string evidence;   // what decided it, for the bake's report
};

// No photograph to read: short hair to the nape.
HairStyle defaultHairStyle(const GenericHead& calibrated);

// `photo`: sRGB, alpha = person mask when `masked`. `hair`, `skin`: the
// person's colours (segment/person_colours.h), sRGB 0-1.
HairStyle estimateHairStyle(const Image8& photo, bool masked, const ViewProjection& view, const GenericHead& calibrated,
                            const std::optional<glm::vec3>& hair, const std::optional<glm::vec3>& skin);

}  // namespace facestyler
