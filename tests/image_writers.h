// Test images written straight with libpng, libjpeg and libexif (not through
// the code under test): the Exif block of a phone photo, and large images
// streamed a row at a time (so a 134-megapixel test input costs no memory).
#pragma once

#include <filesystem>
#include <vector>

namespace facestyler::test_images {

// The Exif block (APP1 payload) with an orientation and a 35 mm focal length.
std::vector<unsigned char> exifBlock(int orientation, int focal35);

// A flat grey image with a gentle gradient; true if it was written.
bool writeGreyJpeg(const std::filesystem::path& path, int width, int height,
                   const std::vector<unsigned char>& exif = {});
bool writeGreyPng(const std::filesystem::path& path, int width, int height);
// `rgba` (width x height, 4 bytes a pixel) enlarged `factor` times (bilinear)
// as a colour JPEG, a row at a time.
bool writeEnlargedJpeg(const std::filesystem::path& path, const unsigned char* rgba, int width, int height, int factor);

}  // namespace facestyler::test_images
