// Image files: PNG through libpng (image/png_codec.h), JPEG through
// libjpeg-turbo (image/jpeg_codec.h), every other format OpenImageIO reads
// (PPM, TIFF, EXR, TGA, BMP, GIF, HDR, CMYK JPEG, ...) through its module,
// loaded on first use (image/oiio_module.h). Images come back upright: an
// Exif orientation (a phone's portrait) is applied as they load. The header is checked
// before any pixel is decoded, so a huge or hostile file is refused before it
// costs memory.
#pragma once

#include "image/image.h"

#include <cstdint>
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace facestyler {

struct ImageLimits {
  int maxSide = 16384;  // pixels on either side (as stored)
  // The most memory one decoded image may take: the larger of its pixels in
  // the file's own type and as held here (RGBA, 4 bytes a pixel), for a JPEG
  // that decodes smaller (enoughSide) at that size. 512 MiB: 134 million
  // pixels, eight times a 16-megapixel phone photo; with a turned copy (Exif
  // orientation) a load peaks near 1 GiB.
  std::uint64_t maxDecodedBytes = 512ull << 20;
  // The caller needs no more than this many pixels on the longer side (0: all
  // of them): a JPEG at least twice as large decodes at 1/2, 1/4 or 1/8 of its
  // size (in the DCT, so neither the time nor the memory of the full image is
  // spent), never below this. Other formats decode whole.
  int enoughSide = 0;
};

struct ImageInfo {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::uint64_t decodedBytes = 0;  // as the file's own pixel type
  bool floatingPoint = false;
  float focalLength35mm = 0.0f;  // EXIF FocalLengthIn35mmFilm, 0 if the file does not say
  int orientation = 1;           // EXIF Orientation (image/orientation.h); width and height are upright
};

// Refuses an image of these sides and decoded size (in the file's own pixel
// type; the RGBA copy held here is counted too) before its pixels are read:
// Error(Format) for no pixels, Error(Limit) naming the limit.
void checkImageLimits(const std::string& name, std::uint64_t width, std::uint64_t height, std::uint64_t decodedBytes,
                      const ImageLimits& limits);

// Opens the header only. Throws Error(Io/Format/Limit) naming the file.
ImageInfo probeImage(const std::filesystem::path& path, const ImageLimits& limits = {});

Image8 loadImage8(const std::filesystem::path& path, const ImageLimits& limits = {});
ImageF loadImageF(const std::filesystem::path& path, const ImageLimits& limits = {});
// A whole image file as bytes (to decode with decodeImage8 and keep, or to
// embed as it is). Throws Error(Io/Limit) naming it.
std::vector<std::byte> readImageFile(const std::filesystem::path& path, std::uint64_t maxBytes = 1ull << 30);
// An image held in memory (a texture embedded in a model file); `name` names it
// in errors and, by its extension, gives the format when it is not PNG.
Image8 decodeImage8(std::span<const std::byte> bytes, const std::string& name, const ImageLimits& limits = {});

// Writes atomically; the format follows the extension. Formats without alpha
// (PPM, JPEG) get RGB.
void saveImage(const std::filesystem::path& path, const Image8& image);
// The bytes of `image` as a PNG or JPEG file (`format` "png" or "jpeg"; JPEG drops alpha).
std::vector<std::byte> encodeImage(const Image8& image, std::string_view format);
void saveImage(const std::filesystem::path& path, const ImageF& image);

}  // namespace facestyler
