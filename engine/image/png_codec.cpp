#include "image/png_codec.h"

#include "core/error.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>

namespace facestyler {
namespace {

// libpng reports errors by longjmp: every function below that calls setjmp
// holds only trivially destructible locals, and the owning C++ objects live in
// their callers, so no destructor is skipped.
struct Source {
  std::FILE* file = nullptr;
  std::span<const std::byte> bytes;
  size_t pos = 0;
};

struct State {
  png_structp png = nullptr;
  png_infop info = nullptr;
  Source source;
  std::vector<std::byte>* out = nullptr;
  char message[400] = {};
};

State& stateOf(png_structp png) { return *static_cast<State*>(png_get_error_ptr(png)); }

void onError(png_structp png, png_const_charp message) {
  std::snprintf(stateOf(png).message, sizeof(State::message), "%s", message ? message : "unknown error");
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}  // ancillary damage: libpng drops the chunk and goes on

void readData(png_structp png, png_bytep to, size_t n) {
  Source& s = static_cast<State*>(png_get_io_ptr(png))->source;
  if (s.file) {
    if (std::fread(to, 1, n, s.file) != n) png_error(png, std::ferror(s.file) ? "read error" : "unexpected end of file");
    return;
  }
  if (s.bytes.size() - s.pos < n) png_error(png, "unexpected end of data");
  std::memcpy(to, s.bytes.data() + s.pos, n);
  s.pos += n;
}

void writeData(png_structp png, png_bytep from, size_t n) {
  State& s = *static_cast<State*>(png_get_io_ptr(png));
  try {
    const auto* b = reinterpret_cast<const std::byte*>(from);
    s.out->insert(s.out->end(), b, b + n);
  } catch (...) {
    png_error(png, "out of memory");
  }
}

void flushData(png_structp) {}

bool readInfo(State& s) {
  if (setjmp(png_jmpbuf(s.png))) return false;
  png_set_read_fn(s.png, &s, readData);
  png_read_info(s.png, s.info);
  return true;
}

// Expands to 4 channels of 8 bits (or of 16 with `keep16`).
bool configure(State& s, bool keep16) {
  if (setjmp(png_jmpbuf(s.png))) return false;
  const png_byte colour = png_get_color_type(s.png, s.info);
  const png_byte depth = png_get_bit_depth(s.png, s.info);
  if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(s.png);
  if (colour == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(s.png);
  if (png_get_valid(s.png, s.info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(s.png);
  if (depth == 16) {
    if (keep16)
      png_set_swap(s.png);  // host order (little-endian)
    else
      png_set_scale_16(s.png);  // v * 255 / 65535, rounded
  }
  if (colour == PNG_COLOR_TYPE_GRAY || colour == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(s.png);
  if (!(colour & PNG_COLOR_MASK_ALPHA) && !png_get_valid(s.png, s.info, PNG_INFO_tRNS))
    png_set_filler(s.png, keep16 && depth == 16 ? 0xFFFF : 0xFF, PNG_FILLER_AFTER);
  png_set_interlace_handling(s.png);
  png_read_update_info(s.png, s.info);
  return true;
}

bool readRows(State& s, png_bytepp rows) {
  if (setjmp(png_jmpbuf(s.png))) return false;
  png_read_image(s.png, rows);
  png_read_end(s.png, nullptr);  // the rest of the file, to IEND: a truncated file is an error
  return true;
}

bool writeAll(State& s, png_uint_32 w, png_uint_32 h, bool alpha, int level, png_bytepp rows) {
  if (setjmp(png_jmpbuf(s.png))) return false;
  png_set_write_fn(s.png, &s, writeData, flushData);
  png_set_IHDR(s.png, s.info, w, h, 8, alpha ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(s.png, level);
  png_write_info(s.png, s.info);
  if (!alpha) png_set_filler(s.png, 0, PNG_FILLER_AFTER);  // drop the fourth byte of each pixel
  png_write_image(s.png, rows);
  png_write_end(s.png, nullptr);
  return true;
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// One read of one PNG: owns libpng's structures and the file.
class Reader {
 public:
  Reader(const std::string& name, std::span<const std::byte> bytes) : name_(name) {
    if (bytes.empty()) {
      file_.reset(std::fopen(name.c_str(), "rb"));
      if (!file_) throwFileError(ErrorKind::Io, name, std::string("cannot open: ") + std::strerror(errno));
      s_.source.file = file_.get();
    } else {
      s_.source.bytes = bytes;
    }
    s_.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &s_, onError, onWarning);
    if (s_.png) s_.info = png_create_info_struct(s_.png);
    if (!s_.png || !s_.info) throwFileError(ErrorKind::Io, name, "out of memory for the PNG reader");
  }
  ~Reader() { png_destroy_read_struct(&s_.png, &s_.info, nullptr); }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  PngHeader header(const ImageLimits& limits) {
    check(readInfo(s_), "cannot read PNG header");
    PngHeader h;
    const png_uint_32 w = png_get_image_width(s_.png, s_.info), ht = png_get_image_height(s_.png, s_.info);
    const png_byte colour = png_get_color_type(s_.png, s_.info);
    const bool trns = png_get_valid(s_.png, s_.info, PNG_INFO_tRNS) != 0;
    h.info.width = int(std::min<png_uint_32>(w, 1u << 30));
    h.info.height = int(std::min<png_uint_32>(ht, 1u << 30));
    h.info.channels = colour == PNG_COLOR_TYPE_PALETTE ? (trns ? 4 : 3) : png_get_channels(s_.png, s_.info);
    bitDepth_ = png_get_bit_depth(s_.png, s_.info);
    h.info.decodedBytes = std::uint64_t(w) * ht * std::uint64_t(h.info.channels) * (bitDepth_ == 16 ? 2u : 1u);
#ifdef PNG_eXIf_SUPPORTED
    h.hasExif = png_get_valid(s_.png, s_.info, PNG_INFO_eXIf) != 0;
#endif
    checkImageLimits(name_, w, ht, h.info.decodedBytes, limits);
    return h;
  }

  // Pixels as 4 channels of T (uint8 or uint16) into `to` (w*h*4).
  template <typename T>
  void pixels(int width, int height, T* to) {
    check(configure(s_, sizeof(T) == 2), "cannot decode pixels");
    if (png_get_rowbytes(s_.png, s_.info) != size_t(width) * 4 * sizeof(T))
      throwFileError(ErrorKind::Format, name_, "unexpected PNG layout");
    std::vector<png_bytep> rows(static_cast<size_t>(height));
    for (size_t y = 0; y < rows.size(); ++y) rows[y] = reinterpret_cast<png_bytep>(to + y * size_t(width) * 4);
    check(readRows(s_, rows.data()), "cannot decode pixels");
  }

  int bitDepth() const { return bitDepth_; }

 private:
  void check(bool ok, const std::string& what) const {
    if (!ok) throwFileError(ErrorKind::Format, name_, what + ": " + s_.message);
  }
  std::string name_;
  std::unique_ptr<std::FILE, FileCloser> file_;
  State s_;
  int bitDepth_ = 8;
};

}  // namespace

bool hasPngSignature(std::span<const std::byte> head) {
  return head.size() >= 8 && png_sig_cmp(reinterpret_cast<png_const_bytep>(head.data()), 0, 8) == 0;
}

PngHeader readPngHeader(const std::string& name, std::span<const std::byte> bytes, const ImageLimits& limits) {
  Reader r(name, bytes);
  return r.header(limits);
}

Image8 decodePng8(const std::string& name, std::span<const std::byte> bytes, const ImageLimits& limits) {
  Reader r(name, bytes);
  const PngHeader h = r.header(limits);
  Image8 image(h.info.width, h.info.height);
  r.pixels(image.width, image.height, image.pixels.data());
  return image;
}

ImageF decodePngF(const std::string& name, std::span<const std::byte> bytes, const ImageLimits& limits) {
  Reader r(name, bytes);
  const PngHeader h = r.header(limits);
  ImageF image(h.info.width, h.info.height);
  if (r.bitDepth() == 16) {
    std::vector<std::uint16_t> raw(image.pixels.size());
    r.pixels(image.width, image.height, raw.data());
    for (size_t i = 0; i < raw.size(); ++i) image.pixels[i] = float(raw[i]) / 65535.0f;
  } else {
    std::vector<std::uint8_t> raw(image.pixels.size());
    r.pixels(image.width, image.height, raw.data());
    for (size_t i = 0; i < raw.size(); ++i) image.pixels[i] = float(raw[i]) / 255.0f;
  }
  return image;
}

std::vector<std::byte> encodePng(const Image8& image, bool alpha, int compressionLevel) {
  if (image.empty()) throw Error(ErrorKind::InvalidInput, "refusing to encode an empty image");
  std::vector<std::byte> out;
  out.reserve(image.pixels.size() / 2);
  State s;
  s.out = &out;
  s.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &s, onError, onWarning);
  if (s.png) s.info = png_create_info_struct(s.png);
  struct Destroy {
    State& s;
    ~Destroy() { png_destroy_write_struct(&s.png, &s.info); }
  } destroy{s};
  if (!s.png || !s.info) throw Error(ErrorKind::Io, "out of memory for the PNG writer");
  std::vector<png_bytep> rows(static_cast<size_t>(image.height));
  for (size_t y = 0; y < rows.size(); ++y)
    rows[y] = const_cast<png_bytep>(image.pixels.data() + y * size_t(image.width) * 4);
  if (!writeAll(s, png_uint_32(image.width), png_uint_32(image.height), alpha, compressionLevel, rows.data()))
    throw Error(ErrorKind::Io, std::string("cannot encode a PNG image: ") + s.message);
  return out;
}

}  // namespace facestyler
