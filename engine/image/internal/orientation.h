// EXIF orientation: how a camera says its pixels must be turned to stand
// upright (a phone held upright stores a landscape image tagged 6). Images are
// loaded upright (image_io); the tag's values, as EXIF 2.3 defines them:
// 1 as stored, 2 mirrored left-right, 3 turned 180 degrees, 4 mirrored top-
// bottom, 5 transposed, 6 turned 90 degrees clockwise, 7 transversed, 8 turned
// 90 degrees anticlockwise.
#pragma once

#include "image/image.h"

namespace facestyler {

// True for the orientations that swap width and height (5-8).
inline bool swapsSides(int orientation) { return orientation >= 5 && orientation <= 8; }

// The upright image; orientations outside 1-8 are taken as 1.
Image8 applyOrientation(Image8 image, int orientation);
ImageF applyOrientation(ImageF image, int orientation);

}  // namespace facestyler
