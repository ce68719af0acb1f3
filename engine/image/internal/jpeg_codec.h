// JPEG through libjpeg-turbo directly, and its Exif block through libexif:
// photographs (the common case) are read without loading OpenImageIO (see
// image/oiio_module.h). Grey, YCbCr and RGB JPEGs, baseline or progressive;
// CMYK and YCCK ones are left to OpenImageIO. Pixels as stored (image_io turns
// them upright by the Exif orientation).
#pragma once

#include "image/image.h"
#include "image/image_io.h"

#include <cstddef>
#include <optional>
#include <span>
#include <string>

namespace facestyler {

// True when `head` starts like a JPEG file (SOI and a marker).
bool hasJpegSignature(std::span<const std::byte> head);

struct JpegHeader {
  ImageInfo info;          // width and height as stored; orientation and focal length from Exif
  bool decodable = false;  // grey, YCbCr or RGB: decodeJpeg8 reads it
};

// `name` names the file in errors; `bytes` (when not empty) is its contents,
// else the file at `name` is read. Throws Error(Io/Format/Limit).
JpegHeader readJpegHeader(const std::string& name, std::span<const std::byte> bytes, const ImageLimits& limits);
// Pixels as stored, RGBA with alpha 255, at 1/2, 1/4 or 1/8 scale when
// limits.enoughSide allows. A file that ends early is an error.
Image8 decodeJpeg8(const std::string& name, std::span<const std::byte> bytes, const ImageLimits& limits);
// Both in one reading of the file: fills `header`, and decodes when it is
// decodable (nullopt for CMYK/YCCK, which OpenImageIO reads).
std::optional<Image8> decodeJpeg8IfDecodable(const std::string& name, std::span<const std::byte> bytes,
                                             const ImageLimits& limits, JpegHeader& header);

}  // namespace facestyler
