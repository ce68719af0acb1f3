// libfacestyler_oiio.so: every image format OpenImageIO reads and writes,
// behind the table of image/oiio_module.h. Built with hidden visibility; only
// facestyler_oiio_api is exported. Errors come back as oiio::Failure, never as
// exceptions across the module's edge.
#include "image/internal/oiio_module.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstring>
#include <memory>

namespace facestyler::oiio {
namespace {

namespace OIIO = OIIO_NAMESPACE;

std::string lastError(const OIIO::ImageInput* in) {
  std::string message = in ? in->geterror() : OIIO::geterror();
  if (message.empty()) message = OIIO::geterror();
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  std::replace(message.begin(), message.end(), '\n', ' ');
  return message.empty() ? std::string("unknown error") : message;
}

template <typename F>
bool guarded(Failure& failure, F&& f) {
  try {
    f();
    return true;
  } catch (const Error& e) {
    failure = {e.kind(), e.what()};
  } catch (const std::bad_alloc&) {
    failure = {ErrorKind::Limit, "out of memory"};
  } catch (const std::exception& e) {
    failure = {ErrorKind::Io, e.what()};
  }
  return false;
}

// An open image and the reader it came through (which must outlive it).
struct Opened {
  std::unique_ptr<OIIO::Filesystem::IOMemReader> memory;
  std::unique_ptr<OIIO::ImageInput> in;
  ImageInfo info;
};

Opened openChecked(const Source& source, const ImageLimits& limits) {
  const std::string& name = source.name;
  Opened o;
  // Colour as stored: no premultiplying by alpha on read (a face map's alpha
  // says which texels were seen; its colour is valid everywhere).
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  if (!source.bytes.empty()) {
    o.memory = std::make_unique<OIIO::Filesystem::IOMemReader>(const_cast<std::byte*>(source.bytes.data()),
                                                               source.bytes.size());
    o.in = OIIO::ImageInput::open(name, &config, o.memory.get());
  } else {
    o.in = OIIO::ImageInput::open(name, &config);
  }
  if (!o.in) {
    const std::string why = lastError(nullptr);
    // No reader knows the name or the bytes: say what is read, not OIIO's question.
    if (why.find("could not find a format reader") != std::string::npos)
      throwFileError(ErrorKind::Format, name,
                     "unsupported image format: neither its name nor its first bytes are of a format read here "
                     "(PNG, JPEG, TIFF, BMP, TGA, PPM/PGM, WebP, HEIF/AVIF, GIF, OpenEXR, HDR, PSD, ...)");
    throwFileError(ErrorKind::Format, name, "cannot read image: " + why);
  }
  const OIIO::ImageSpec& spec = o.in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throwFileError(ErrorKind::Format, name, "image has no pixels");  // (negative sides cannot reach the check below)
  if (spec.depth > 1) throwFileError(ErrorKind::Format, name, "volume images are not supported");
  if (spec.deep) throwFileError(ErrorKind::Format, name, "deep images are not supported");
  ImageInfo& info = o.info;
  info.width = spec.width;
  info.height = spec.height;
  info.channels = spec.nchannels;
  info.decodedBytes = std::uint64_t(spec.width) * std::uint64_t(spec.height) * std::uint64_t(spec.nchannels) *
                      std::uint64_t(std::max<size_t>(spec.format.size(), 1));
  info.floatingPoint = spec.format.is_floating_point();
  info.focalLength35mm = std::max(0.0f, spec.get_float_attribute("Exif:FocalLengthIn35mmFilm", 0.0f));
  info.orientation = spec.get_int_attribute("Orientation", 1);
  if (info.orientation < 1 || info.orientation > 8) info.orientation = 1;
  checkImageLimits(name, std::uint64_t(spec.width), std::uint64_t(spec.height), info.decodedBytes, limits);
  return o;
}

template <typename T>
Image<T> loadAs(const Source& source, const ImageLimits& limits, OIIO::TypeDesc type, T opaque, ImageInfo& info) {
  Opened o = openChecked(source, limits);
  info = o.info;
  const int nc = o.info.channels;
  std::vector<T> raw(size_t(o.info.width) * size_t(o.info.height) * size_t(nc));
  if (!o.in->read_image(0, 0, 0, nc, type, raw.data()))
    throwFileError(ErrorKind::Format, source.name, "cannot decode pixels: " + lastError(o.in.get()));
  o.in->close();
  Image<T> image(o.info.width, o.info.height);
  const size_t count = size_t(o.info.width) * size_t(o.info.height);
  for (size_t i = 0; i < count; ++i) {
    const T* src = raw.data() + i * size_t(nc);
    T* dst = image.pixels.data() + i * 4;
    if (nc == 1 || nc == 2) {
      dst[0] = dst[1] = dst[2] = src[0];
      dst[3] = nc == 2 ? src[1] : opaque;
    } else {
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
      dst[3] = nc >= 4 ? src[3] : opaque;
    }
  }
  return image;
}

// Writes `pixels` through `out` (opened on `target`), RGBA or RGB as the format allows.
void encodeThrough(OIIO::ImageOutput& out, const std::string& name, const std::string& target, const Pixels& pixels,
                   const EncodeSettings& settings) {
  const OIIO::TypeDesc type = pixels.isFloat ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
  const int nc = out.supports("alpha") ? 4 : 3;
  const size_t count = size_t(pixels.width) * size_t(pixels.height), texel = type.size();
  // Slack after the pixels: OpenImageIO 2.4's HEIF writer copies each row with
  // libheif's plane stride (rounded up, e.g. 256 bytes for a 148-byte row), so
  // its last row reads past the image (AddressSanitizer caught it). The slack
  // is never part of the image; one padded row of it is enough for any stride.
  const size_t rowBytes = size_t(pixels.width) * size_t(nc) * texel;
  std::vector<std::byte> packed(count * size_t(nc) * texel + std::max<size_t>(4096, 2 * rowBytes));
  const auto* src = static_cast<const std::byte*>(pixels.data);
  for (size_t i = 0; i < count; ++i)
    std::memcpy(packed.data() + i * size_t(nc) * texel, src + i * 4 * texel, size_t(nc) * texel);
  OIIO::ImageSpec spec(pixels.width, pixels.height, nc, type);
  spec.attribute("png:compressionLevel", settings.pngCompression);
  spec.attribute("CompressionQuality", settings.jpegQuality);
  spec.attribute("tiff:write_exif", 0);  // OIIO 2.4 with libtiff 4.5 fails on an empty Exif block
  if (!out.open(target, spec)) throwFileError(ErrorKind::Io, name, "cannot open for writing: " + out.geterror());
  if (!out.write_image(type, packed.data()))
    throwFileError(ErrorKind::Io, name, "cannot write pixels: " + out.geterror());
  if (!out.close() || out.has_error()) throwFileError(ErrorKind::Io, name, "cannot finish writing: " + out.geterror());
}

bool probe(const Source& source, const ImageLimits& limits, ImageInfo& info, Failure& failure) {
  return guarded(failure, [&] {
    Opened o = openChecked(source, limits);
    o.in->close();
    info = o.info;
  });
}

bool load8(const Source& source, const ImageLimits& limits, Image8& image, ImageInfo& info, Failure& failure) {
  return guarded(failure,
                 [&] { image = loadAs<std::uint8_t>(source, limits, OIIO::TypeDesc::UINT8, std::uint8_t(255), info); });
}

bool loadF(const Source& source, const ImageLimits& limits, ImageF& image, ImageInfo& info, Failure& failure) {
  return guarded(failure, [&] { image = loadAs<float>(source, limits, OIIO::TypeDesc::FLOAT, 1.0f, info); });
}

bool encodesToMemory(const std::string& name) {
  auto probe = OIIO::ImageOutput::create(name);
  if (!probe || !probe->supports("ioproxy")) return false;
  const std::string format = probe->format_name();
  // The encoders whose memory output this project tests (TIFF's fails on its Exif block in OIIO 2.4).
  return format == "png" || format == "pnm" || format == "jpeg" || format == "bmp";
}

bool encode(const std::string& name, const Pixels& pixels, const EncodeSettings& settings,
            std::vector<std::byte>& bytes, Failure& failure) {
  return guarded(failure, [&] {
    std::vector<unsigned char> encoded;
    OIIO::Filesystem::IOVecOutput proxy(encoded);
    auto out = OIIO::ImageOutput::create(name, &proxy);
    if (!out) throwFileError(ErrorKind::Io, name, "no image writer for this file type: " + lastError(nullptr));
    encodeThrough(*out, name, name, pixels, settings);
    out.reset();
    bytes.resize(encoded.size());
    std::memcpy(bytes.data(), encoded.data(), encoded.size());
  });
}

bool writeFile(const std::string& name, const std::string& target, const Pixels& pixels, Failure& failure) {
  return guarded(failure, [&] {
    auto out = OIIO::ImageOutput::create(name);
    if (!out) throwFileError(ErrorKind::Io, name, "no image writer for this file type: " + lastError(nullptr));
    encodeThrough(*out, name, target, pixels, EncodeSettings{});
  });
}

const Api kApi{kApiVersion, probe, load8, loadF, encodesToMemory, encode, writeFile};

}  // namespace
}  // namespace facestyler::oiio

extern "C" __attribute__((visibility("default"))) const facestyler::oiio::Api* facestyler_oiio_api() {
  return &facestyler::oiio::kApi;
}
