// Plain CPU images: RGBA, row-major, top row first. Image8 holds 8-bit sRGB
// encoded values (what photographs are), ImageF holds float values as stored
// in the file (linear for EXR/HDR).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace facestyler {

template <typename T>
struct Image {
  static constexpr int kChannels = 4;
  int width = 0;
  int height = 0;
  std::vector<T> pixels;  // width * height * 4

  Image() = default;
  Image(int w, int h, T fill = T{}) : width(w), height(h), pixels(size_t(w) * size_t(h) * kChannels, fill) {}

  bool empty() const { return width <= 0 || height <= 0; }
  T* at(int x, int y) { return pixels.data() + (size_t(y) * size_t(width) + size_t(x)) * kChannels; }
  const T* at(int x, int y) const {
    return pixels.data() + (size_t(y) * size_t(width) + size_t(x)) * kChannels;
  }
  size_t byteSize() const { return pixels.size() * sizeof(T); }
};

using Image8 = Image<std::uint8_t>;
using ImageF = Image<float>;

}  // namespace facestyler
