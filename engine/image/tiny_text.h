// Numbers drawn into an image with a 3x5 pixel font (digits, 'x', '.', '/'):
// chart labels and the viewer's frame-rate overlay. Other characters advance.
#pragma once

#include "image/image.h"

#include <array>
#include <string_view>

namespace facestyler {

void drawTinyText(Image8& image, int x, int y, std::string_view text, int scale, std::array<uint8_t, 3> color);
// Width in pixels of `text` at `scale`.
inline int tinyTextWidth(std::string_view text, int scale) { return int(text.size()) * 4 * scale; }

}  // namespace facestyler
