#include "image_writers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <csetjmp>
#include <functional>
#include <jpeglib.h>
#include <libexif/exif-data.h>
#include <png.h>

namespace facestyler::test_images {

std::vector<unsigned char> exifBlock(int orientation, int focal35) {
  ExifData* exif = exif_data_new();
  exif_data_set_byte_order(exif, EXIF_BYTE_ORDER_MOTOROLA);
  auto put = [&](ExifIfd ifd, ExifTag tag, int value) {
    ExifEntry* e = exif_entry_new();
    exif_content_add_entry(exif->ifd[ifd], e);
    exif_entry_initialize(e, tag);
    exif_set_short(e->data, EXIF_BYTE_ORDER_MOTOROLA, ExifShort(value));
    exif_entry_unref(e);
  };
  put(EXIF_IFD_0, EXIF_TAG_ORIENTATION, orientation);
  put(EXIF_IFD_EXIF, EXIF_TAG_FOCAL_LENGTH_IN_35MM_FILM, focal35);
  unsigned char* data = nullptr;
  unsigned int size = 0;
  exif_data_save_data(exif, &data, &size);
  std::vector<unsigned char> out(data, data + size);
  std::free(data);
  exif_data_unref(exif);
  return out;
}

namespace {

// A JPEG of `components` (1: grey, 3: RGB) written a row at a time, each row
// filled by `fill(y, row)`.
bool writeJpegRows(const std::filesystem::path& path, int width, int height, int components, int quality,
                   const std::vector<unsigned char>& exif,
                   const std::function<void(int, std::vector<unsigned char>&)>& fill) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  jpeg_compress_struct c{};
  jpeg_error_mgr err{};
  c.err = jpeg_std_error(&err);
  jpeg_create_compress(&c);
  jpeg_stdio_dest(&c, f);
  c.image_width = JDIMENSION(width);
  c.image_height = JDIMENSION(height);
  c.input_components = components;
  c.in_color_space = components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_set_defaults(&c);
  jpeg_set_quality(&c, quality, TRUE);
  jpeg_start_compress(&c, TRUE);
  if (!exif.empty()) jpeg_write_marker(&c, JPEG_APP0 + 1, exif.data(), unsigned(exif.size()));
  std::vector<unsigned char> row(static_cast<size_t>(width) * size_t(components));
  for (int y = 0; y < height; ++y) {
    fill(y, row);
    JSAMPROW r = row.data();
    jpeg_write_scanlines(&c, &r, 1);
  }
  jpeg_finish_compress(&c);
  jpeg_destroy_compress(&c);
  return std::fclose(f) == 0;
}

}  // namespace

bool writeGreyJpeg(const std::filesystem::path& path, int width, int height, const std::vector<unsigned char>& exif) {
  return writeJpegRows(path, width, height, 1, 50, exif, [&](int y, std::vector<unsigned char>& row) {
    for (int x = 0; x < width; ++x) row[size_t(x)] = static_cast<unsigned char>(96 + (x / 64 + y / 64) % 64);
  });
}

bool writeEnlargedJpeg(const std::filesystem::path& path, const unsigned char* rgba, int width, int height,
                       int factor) {
  auto at = [&](int x, int y, int k) {
    return float(rgba[(size_t(std::clamp(y, 0, height - 1)) * size_t(width) + size_t(std::clamp(x, 0, width - 1))) * 4 +
                      size_t(k)]);
  };
  return writeJpegRows(path, width * factor, height * factor, 3, 90, {}, [&](int y, std::vector<unsigned char>& row) {
    const float sy = (float(y) + 0.5f) / float(factor) - 0.5f;  // bilinear, pixel centres aligned
    const int y0 = int(std::floor(sy));
    const float fy = sy - float(y0);
    for (int x = 0; x < width * factor; ++x) {
      const float sx = (float(x) + 0.5f) / float(factor) - 0.5f;
      const int x0 = int(std::floor(sx));
      const float fx = sx - float(x0);
      for (int k = 0; k < 3; ++k) {
        const float top = at(x0, y0, k) * (1 - fx) + at(x0 + 1, y0, k) * fx;
        const float bottom = at(x0, y0 + 1, k) * (1 - fx) + at(x0 + 1, y0 + 1, k) * fx;
        row[size_t(x) * 3 + size_t(k)] = static_cast<unsigned char>(std::lround(top * (1 - fy) + bottom * fy));
      }
    }
  });
}

namespace {

bool writePngRows(png_structp png, png_infop info, int width, int height, std::FILE* f) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, f);
  png_set_compression_level(png, 1);
  png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  std::vector<png_byte> row(static_cast<size_t>(width));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) row[size_t(x)] = png_byte(96 + (x / 64 + y / 64) % 64);
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

bool writeGreyPng(const std::filesystem::path& path, int width, int height) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  const bool ok = writePngRows(png, info, width, height, f);
  png_destroy_write_struct(&png, &info);
  return std::fclose(f) == 0 && ok;
}

}  // namespace facestyler::test_images
