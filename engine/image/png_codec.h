// PNG through libpng directly: the format of every map this project writes
// and reads back (face, hair, iris, eyeball, mouth, previews), decoded and
// encoded without OpenImageIO's 260 shared libraries (whose loading alone
// costs a command ~0.45 s; image/oiio_module.h loads them only for other
// formats). Values as stored, like OpenImageIO's reader: no gamma applied, no
// premultiplying; palette and grey expanded, 16-bit kept for the float path.
#pragma once

#include "image/image.h"
#include "image/image_io.h"

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace facestyler {

// True when `head` starts with the PNG signature (8 bytes).
bool hasPngSignature(std::span<const std::byte> head);

// What the header says. `hasExif`: an eXIf chunk before the pixels.
struct PngHeader {
  ImageInfo info;
  bool hasExif = false;
};

// `name` names the file in errors; `bytes` (when not empty) is the file's
// contents, else the file at `name` is read. Throws Error(Io/Format/Limit).
PngHeader readPngHeader(const std::string& name, std::span<const std::byte> bytes, const ImageLimits& limits);
Image8 decodePng8(const std::string& name, std::span<const std::byte> bytes, const ImageLimits& limits);
ImageF decodePngF(const std::string& name, std::span<const std::byte> bytes, const ImageLimits& limits);

// RGBA (or RGB with `alpha` false) 8-bit PNG; zlib level 0-9.
std::vector<std::byte> encodePng(const Image8& image, bool alpha, int compressionLevel);

}  // namespace facestyler
