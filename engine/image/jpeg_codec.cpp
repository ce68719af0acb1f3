#include "image/internal/jpeg_codec.h"

#include "core/error.h"

#include <cstdio>
// jpeglib.h needs FILE and size_t declared first.
#include <jpeglib.h>
#include <jerror.h>
#include <libexif/exif-data.h>

#include <algorithm>
#include <csetjmp>
#include <cstring>
#include <memory>
#include <vector>

namespace facestyler {
namespace {

// libjpeg reports errors by longjmp: the functions that call setjmp hold only
// trivially destructible locals; the owning objects live in their callers.
struct ErrorManager {
  jpeg_error_mgr pub;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = {};
  bool endedEarly = false;
};

void onError(j_common_ptr cinfo) {
  auto* e = reinterpret_cast<ErrorManager*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, e->message);
  std::longjmp(e->jump, 1);
}

void onMessage(j_common_ptr cinfo, int level) {
  auto* e = reinterpret_cast<ErrorManager*>(cinfo->err);
  if (level < 0 && cinfo->err->msg_code == JWRN_JPEG_EOF) e->endedEarly = true;  // other warnings: decoded anyway
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

bool readHeader(jpeg_decompress_struct& c, ErrorManager& e) {
  if (setjmp(e.jump)) return false;
  jpeg_save_markers(&c, JPEG_APP0 + 1, 0xFFFF);  // Exif
  jpeg_read_header(&c, TRUE);
  return true;
}

// The output size at 1/denominator scale.
bool outputSize(jpeg_decompress_struct& c, ErrorManager& e, unsigned denominator) {
  if (setjmp(e.jump)) return false;
  c.out_color_space = JCS_EXT_RGBA;
  c.scale_num = 1;
  c.scale_denom = denominator;
  jpeg_calc_output_dimensions(&c);
  return true;
}

bool decodeRows(jpeg_decompress_struct& c, ErrorManager& e, unsigned char* to, size_t stride) {
  if (setjmp(e.jump)) return false;
  jpeg_start_decompress(&c);
  while (c.output_scanline < c.output_height) {
    JSAMPROW row = to + size_t(c.output_scanline) * stride;
    jpeg_read_scanlines(&c, &row, 1);
  }
  jpeg_finish_decompress(&c);
  return true;
}

// Orientation and focal length from the Exif block, when there is one.
void readExif(jpeg_decompress_struct& c, ImageInfo& info) {
  for (jpeg_saved_marker_ptr m = c.marker_list; m; m = m->next) {
    if (m->marker != JPEG_APP0 + 1 || m->data_length < 6 || std::memcmp(m->data, "Exif\0\0", 6) != 0) continue;
    std::unique_ptr<ExifData, void (*)(ExifData*)> exif(exif_data_new_from_data(m->data, m->data_length),
                                                        exif_data_unref);
    if (!exif) return;
    const ExifByteOrder order = exif_data_get_byte_order(exif.get());
    if (ExifEntry* o = exif_content_get_entry(exif->ifd[EXIF_IFD_0], EXIF_TAG_ORIENTATION);
        o && o->format == EXIF_FORMAT_SHORT && o->components >= 1) {
      const int v = exif_get_short(o->data, order);
      if (v >= 1 && v <= 8) info.orientation = v;
    }
    if (ExifEntry* f = exif_content_get_entry(exif->ifd[EXIF_IFD_EXIF], EXIF_TAG_FOCAL_LENGTH_IN_35MM_FILM);
        f && f->format == EXIF_FORMAT_SHORT && f->components >= 1)
      info.focalLength35mm = float(exif_get_short(f->data, order));
    return;
  }
}

// One read of one JPEG: owns libjpeg's state and the file.
class Reader {
public:
  Reader(const std::string& name, std::span<const std::byte> bytes) : name_(name) {
    c_.err = jpeg_std_error(&e_.pub);
    e_.pub.error_exit = onError;
    e_.pub.emit_message = onMessage;
    jpeg_create_decompress(&c_);
    if (bytes.empty()) {
      file_.reset(std::fopen(name.c_str(), "rb"));
      if (!file_) throwFileError(ErrorKind::Io, name, std::string("cannot open: ") + std::strerror(errno));
      jpeg_stdio_src(&c_, file_.get());
    } else {
      jpeg_mem_src(&c_, reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<unsigned long>(bytes.size()));
    }
  }
  ~Reader() { jpeg_destroy_decompress(&c_); }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  JpegHeader header(const ImageLimits& limits) {
    if (!readHeader(c_, e_))
      throwFileError(ErrorKind::Format, name_, std::string("cannot read JPEG header: ") + e_.message);
    JpegHeader h;
    h.info.width = int(c_.image_width);
    h.info.height = int(c_.image_height);
    h.info.channels = c_.num_components;
    h.info.decodedBytes = std::uint64_t(c_.image_width) * c_.image_height * std::uint64_t(c_.num_components);
    h.decodable =
        c_.jpeg_color_space == JCS_GRAYSCALE || c_.jpeg_color_space == JCS_YCbCr || c_.jpeg_color_space == JCS_RGB;
    readExif(c_, h.info);
    // The budget holds for what is decoded: at 1/2 .. 1/8 when that is enough.
    const unsigned d = denominator(limits.enoughSide);
    const std::uint64_t w = (c_.image_width + d - 1) / d, ht = (c_.image_height + d - 1) / d;
    if (c_.image_width > unsigned(limits.maxSide) || c_.image_height > unsigned(limits.maxSide))
      checkImageLimits(name_, c_.image_width, c_.image_height, h.info.decodedBytes,
                       limits);  // names the sides as stored
    checkImageLimits(name_, w, ht, w * ht * std::uint64_t(c_.num_components), limits);
    return h;
  }

  // The smallest of 1, 1/2, 1/4, 1/8 scale that keeps `enoughSide` on the longer side.
  unsigned denominator(int enoughSide) const {
    unsigned d = 1;
    const unsigned longer = std::max(c_.image_width, c_.image_height);
    while (enoughSide > 0 && d < 8 && longer / (d * 2) >= unsigned(enoughSide)) d *= 2;
    return d;
  }

  Image8 pixels(int enoughSide) {
    const unsigned denominator = this->denominator(enoughSide);
    if (!outputSize(c_, e_, denominator))
      throwFileError(ErrorKind::Format, name_, std::string("cannot decode pixels: ") + e_.message);
    Image8 image(int(c_.output_width), int(c_.output_height));
    if (!decodeRows(c_, e_, image.pixels.data(), size_t(image.width) * 4))
      throwFileError(ErrorKind::Format, name_, std::string("cannot decode pixels: ") + e_.message);
    if (e_.endedEarly) throwFileError(ErrorKind::Format, name_, "the JPEG data ends early (a truncated file)");
    return image;
  }

private:
  std::string name_;
  std::unique_ptr<std::FILE, FileCloser> file_;
  ErrorManager e_;
  jpeg_decompress_struct c_{};
};

}  // namespace

bool hasJpegSignature(std::span<const std::byte> head) {
  return head.size() >= 3 && head[0] == std::byte{0xFF} && head[1] == std::byte{0xD8} && head[2] == std::byte{0xFF};
}

JpegHeader readJpegHeader(const std::string& name, std::span<const std::byte> bytes, const ImageLimits& limits) {
  Reader r(name, bytes);
  return r.header(limits);
}

std::optional<Image8> decodeJpeg8IfDecodable(const std::string& name, std::span<const std::byte> bytes,
                                             const ImageLimits& limits, JpegHeader& header) {
  Reader r(name, bytes);
  header = r.header(limits);
  if (!header.decodable) return std::nullopt;
  return r.pixels(limits.enoughSide);
}

Image8 decodeJpeg8(const std::string& name, std::span<const std::byte> bytes, const ImageLimits& limits) {
  Reader r(name, bytes);
  const JpegHeader h = r.header(limits);
  if (!h.decodable) throwFileError(ErrorKind::Format, name, "a CMYK or YCCK JPEG (read through OpenImageIO)");
  return r.pixels(limits.enoughSide);
}

}  // namespace facestyler
