// The thesis's "Prepare Images": photographs larger than the texture limit are
// shrunk with a box filter that averages the source pixels each output pixel
// covers (area-weighted, so non-integer ratios keep every source pixel's
// contribution); missing side views are recovered by mirroring.
#pragma once

#include "image/image.h"

#include <glm/glm.hpp>

namespace facestyler {

// Returns `image` unchanged when both sides are <= maxSide; otherwise scales it
// so the longer side is maxSide, keeping the aspect ratio. 8-bit images are
// averaged in linear light and re-encoded to sRGB.
Image8 boxDownsample(const Image8& image, int maxSide);
ImageF boxDownsample(const ImageF& image, int maxSide);

// Box filter to an explicit size (each side no larger than the source).
Image8 boxResize(const Image8& image, int width, int height);
ImageF boxResize(const ImageF& image, int width, int height);

// Bilinear sample of an 8-bit image at pixel coordinates (x, y; pixel centres
// at +0.5), clamped to the edges.
glm::vec4 sampleBilinear(const Image8& image, glm::vec2 pixel);

// Mirror left-right (a left view made from the right one, and vice versa).
Image8 mirrorHorizontal(const Image8& image);
ImageF mirrorHorizontal(const ImageF& image);

// sRGB <-> linear for one 8-bit channel value.
float srgbToLinear(std::uint8_t v);
std::uint8_t linearToSrgb(float v);

}  // namespace facestyler
