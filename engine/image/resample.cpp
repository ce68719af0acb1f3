#include "image/resample.h"

#include "core/error.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace facestyler {
namespace {

struct Tap {
  int index;
  float weight;
};

// For each output coordinate, the source pixels it covers and their overlap.
std::vector<std::vector<Tap>> boxTaps(int srcSize, int dstSize) {
  std::vector<std::vector<Tap>> taps(static_cast<size_t>(dstSize));
  const double scale = double(srcSize) / double(dstSize);
  for (int o = 0; o < dstSize; ++o) {
    const double lo = o * scale;
    const double hi = (o + 1) * scale;
    double total = 0.0;
    for (int s = int(std::floor(lo)); s < int(std::ceil(hi)) && s < srcSize; ++s) {
      const double overlap = std::min<double>(hi, s + 1) - std::max<double>(lo, s);
      if (overlap > 1e-9) {
        taps[size_t(o)].push_back({s, float(overlap)});
        total += overlap;
      }
    }
    for (Tap& t : taps[size_t(o)]) t.weight = float(t.weight / total);
  }
  return taps;
}

ImageF resizeLinear(const ImageF& src, int width, int height) {
  if (width <= 0 || height <= 0 || width > src.width || height > src.height)
    throw Error(ErrorKind::InvalidInput, "box filter can only shrink an image");
  const auto tx = boxTaps(src.width, width);
  const auto ty = boxTaps(src.height, height);
  // Separable: rows first, then columns.
  ImageF rows(width, src.height);
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < width; ++x) {
      std::array<float, 4> acc{};
      for (const Tap& t : tx[size_t(x)]) {
        const float* p = src.at(t.index, y);
        for (int c = 0; c < 4; ++c) acc[size_t(c)] += p[c] * t.weight;
      }
      std::copy(acc.begin(), acc.end(), rows.at(x, y));
    }
  ImageF out(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::array<float, 4> acc{};
      for (const Tap& t : ty[size_t(y)]) {
        const float* p = rows.at(x, t.index);
        for (int c = 0; c < 4; ++c) acc[size_t(c)] += p[c] * t.weight;
      }
      std::copy(acc.begin(), acc.end(), out.at(x, y));
    }
  return out;
}

void fitSize(int w, int h, int maxSide, int& outW, int& outH) {
  if (maxSide <= 0) throw Error(ErrorKind::InvalidInput, "maximum texture size must be positive");
  const double s = double(maxSide) / double(std::max(w, h));
  outW = std::clamp(int(std::lround(w * s)), 1, maxSide);
  outH = std::clamp(int(std::lround(h * s)), 1, maxSide);
}

template <typename T>
Image<T> mirror(const Image<T>& image) {
  Image<T> out(image.width, image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      std::copy_n(image.at(image.width - 1 - x, y), 4, out.at(x, y));
  return out;
}

}  // namespace

float srgbToLinear(std::uint8_t v) {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) {
      const float c = float(i) / 255.0f;
      t[size_t(i)] = c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
    }
    return t;
  }();
  return table[v];
}

std::uint8_t linearToSrgb(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  const float c = v <= 0.0031308f ? v * 12.92f : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
  return std::uint8_t(std::lround(c * 255.0f));
}

ImageF boxResize(const ImageF& image, int width, int height) {
  if (width == image.width && height == image.height) return image;
  return resizeLinear(image, width, height);
}

Image8 boxResize(const Image8& image, int width, int height) {
  if (width == image.width && height == image.height) return image;
  if (width <= 0 || height <= 0 || width > image.width || height > image.height)
    throw Error(ErrorKind::InvalidInput, "box filter can only shrink an image");
  // As resizeLinear (rows first, then columns; the same sums in the same
  // order), one output row at a time: the source is made linear a row at a
  // time, never as a whole float copy (4x its bytes).
  std::array<float, 256> toLinear{};
  for (int v = 0; v < 256; ++v) toLinear[size_t(v)] = srgbToLinear(std::uint8_t(v));
  const auto tx = boxTaps(image.width, width);
  const auto ty = boxTaps(image.height, height);
  std::vector<float> rowBuffer(size_t(width) * 4), acc(size_t(width) * 4);
  Image8 out(width, height);
  for (int y = 0; y < height; ++y) {
    std::fill(acc.begin(), acc.end(), 0.0f);
    for (const Tap& r : ty[size_t(y)]) {
      for (int x = 0; x < width; ++x) {
        std::array<float, 4> sum{};
        for (const Tap& t : tx[size_t(x)]) {
          const std::uint8_t* p = image.at(t.index, r.index);
          for (int c = 0; c < 3; ++c) sum[size_t(c)] += toLinear[p[c]] * t.weight;
          sum[3] += float(p[3]) / 255.0f * t.weight;
        }
        std::copy(sum.begin(), sum.end(), rowBuffer.begin() + std::ptrdiff_t(x) * 4);
      }
      for (size_t i = 0; i < acc.size(); ++i) acc[i] += rowBuffer[i] * r.weight;
    }
    std::uint8_t* o = out.at(0, y);
    for (size_t i = 0; i < acc.size(); ++i)
      o[i] = (i % 4 == 3) ? std::uint8_t(std::lround(std::clamp(acc[i], 0.0f, 1.0f) * 255.0f)) : linearToSrgb(acc[i]);
  }
  return out;
}

Image8 boxDownsample(const Image8& image, int maxSide) {
  if (image.width <= maxSide && image.height <= maxSide) return image;
  int w = 0, h = 0;
  fitSize(image.width, image.height, maxSide, w, h);
  return boxResize(image, w, h);
}

ImageF boxDownsample(const ImageF& image, int maxSide) {
  if (image.width <= maxSide && image.height <= maxSide) return image;
  int w = 0, h = 0;
  fitSize(image.width, image.height, maxSide, w, h);
  return boxResize(image, w, h);
}

Image8 mirrorHorizontal(const Image8& image) { return mirror(image); }
ImageF mirrorHorizontal(const ImageF& image) { return mirror(image); }

glm::vec4 sampleBilinear(const Image8& image, glm::vec2 pixel) {
  const float x = std::clamp(pixel.x - 0.5f, 0.0f, float(image.width - 1));
  const float y = std::clamp(pixel.y - 0.5f, 0.0f, float(image.height - 1));
  const int x0 = int(x), y0 = int(y);
  const int x1 = std::min(x0 + 1, image.width - 1), y1 = std::min(y0 + 1, image.height - 1);
  const float fx = x - float(x0), fy = y - float(y0);
  glm::vec4 out(0.0f);
  for (int c = 0; c < 4; ++c) {
    const float top = image.at(x0, y0)[c] * (1 - fx) + image.at(x1, y0)[c] * fx;
    const float bottom = image.at(x0, y1)[c] * (1 - fx) + image.at(x1, y1)[c] * fx;
    out[c] = top * (1 - fy) + bottom * fy;
  }
  return out;
}

}  // namespace facestyler
