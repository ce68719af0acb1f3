// Image comparison for golden-image tests and round-trip checks.
#pragma once

#include "image/image.h"

#include <filesystem>
#include <string>

namespace facestyler {

struct ImageComparison {
  bool sameSize = false;
  double fractionWithinTolerance = 0.0;  // pixels whose every channel is within tolerance
  int maxChannelDifference = 0;
  Image8 diff;  // |a-b| scaled x8 per channel, opaque; empty if sizes differ
};

// Compares RGB channels (alpha ignored).
ImageComparison compareImages(const Image8& actual, const Image8& expected, int tolerance);

// The golden-image rule: every channel within `tolerance` on at least
// `minFraction` of the pixels.
bool matchesGolden(const ImageComparison& c, double minFraction = 0.999);

// Peak signal-to-noise ratio in dB over RGB of the pixels where mask (alpha of
// `mask`) is non-zero; mask may be empty for all pixels.
double psnr(const Image8& a, const Image8& b, const Image8* mask = nullptr);

}  // namespace facestyler
