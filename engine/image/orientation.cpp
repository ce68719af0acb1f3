#include "image/internal/orientation.h"

#include <algorithm>
#include <cstring>

namespace facestyler {
namespace {

template <typename T>
Image<T> orient(Image<T> in, int o) {
  if (o < 2 || o > 8 || in.empty()) return in;
  const int w = in.width, h = in.height;
  Image<T> out(swapsSides(o) ? h : w, swapsSides(o) ? w : h);
  // Each upright pixel (x, y) takes the stored pixel at (sx, sy).
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      int sx = x, sy = y;
      switch (o) {
        case 2: sx = w - 1 - x; break;
        case 3:
          sx = w - 1 - x;
          sy = h - 1 - y;
          break;
        case 4: sy = h - 1 - y; break;
        case 5:
          sx = y;
          sy = x;
          break;
        case 6:
          sx = y;
          sy = h - 1 - x;
          break;
        case 7:
          sx = w - 1 - y;
          sy = h - 1 - x;
          break;
        case 8:
          sx = w - 1 - y;
          sy = x;
          break;
        default: break;
      }
      std::memcpy(out.at(x, y), in.at(sx, sy), sizeof(T) * 4);
    }
  return out;
}

}  // namespace

Image8 applyOrientation(Image8 image, int orientation) { return orient(std::move(image), orientation); }
ImageF applyOrientation(ImageF image, int orientation) { return orient(std::move(image), orientation); }

}  // namespace facestyler
