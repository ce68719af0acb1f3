#include "image/internal/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace facestyler {

ImageComparison compareImages(const Image8& actual, const Image8& expected, int tolerance) {
  ImageComparison result;
  result.sameSize = actual.width == expected.width && actual.height == expected.height && !actual.empty();
  if (!result.sameSize) return result;
  result.diff = Image8(actual.width, actual.height, 255);
  size_t within = 0;
  const size_t count = size_t(actual.width) * size_t(actual.height);
  for (size_t i = 0; i < count; ++i) {
    int worst = 0;
    for (size_t c = 0; c < 3; ++c) {
      const int d = std::abs(int(actual.pixels[i * 4 + c]) - int(expected.pixels[i * 4 + c]));
      worst = std::max(worst, d);
      result.diff.pixels[i * 4 + c] = std::uint8_t(std::min(255, d * 8));
    }
    result.maxChannelDifference = std::max(result.maxChannelDifference, worst);
    if (worst <= tolerance) ++within;
  }
  result.fractionWithinTolerance = double(within) / double(count);
  return result;
}

bool matchesGolden(const ImageComparison& c, double minFraction) {
  return c.sameSize && c.fractionWithinTolerance >= minFraction;
}

double psnr(const Image8& a, const Image8& b, const Image8* mask) {
  if (a.width != b.width || a.height != b.height) return 0.0;
  double sum = 0.0;
  size_t n = 0;
  const size_t count = size_t(a.width) * size_t(a.height);
  for (size_t i = 0; i < count; ++i) {
    if (mask && mask->pixels[i * 4 + 3] == 0) continue;
    for (size_t c = 0; c < 3; ++c) {
      const double d = double(a.pixels[i * 4 + c]) - double(b.pixels[i * 4 + c]);
      sum += d * d;
    }
    n += 3;
  }
  if (n == 0) return 0.0;
  const double mse = sum / double(n);
  if (mse <= 0.0) return std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace facestyler
