#include "image/image_io.h"

#include "core/atomic_file.h"
#include "core/error.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <span>
#include <string>

namespace facestyler {
namespace {

namespace OIIO = OIIO_NAMESPACE;

std::string lastOiioError(const OIIO::ImageInput* in) {
  std::string message = in ? in->geterror() : OIIO::geterror();
  if (message.empty()) message = OIIO::geterror();
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  std::replace(message.begin(), message.end(), '\n', ' ');
  return message.empty() ? std::string("unknown error") : message;
}

std::unique_ptr<OIIO::ImageInput> openChecked(const std::filesystem::path& path, const ImageLimits& limits,
                                              ImageInfo& info) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throwFileError(ErrorKind::Io, name, "no such file");
  if (std::filesystem::is_directory(path, ec)) throwFileError(ErrorKind::Io, name, "is a directory");
  // Colour as stored: no premultiplying by alpha on read (a face map's alpha
  // says which texels were seen; its colour is valid everywhere).
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(name, &config);
  if (!in) throwFileError(ErrorKind::Format, name, "cannot read image: " + lastOiioError(nullptr));
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throwFileError(ErrorKind::Format, name, "image has no pixels");
  if (spec.depth > 1) throwFileError(ErrorKind::Format, name, "volume images are not supported");
  if (spec.deep) throwFileError(ErrorKind::Format, name, "deep images are not supported");
  if (spec.width > limits.maxSide || spec.height > limits.maxSide)
    throwFileError(ErrorKind::Limit, name,
                   "image is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                       ", more than " + std::to_string(limits.maxSide) + " pixels on a side");
  info.width = spec.width;
  info.height = spec.height;
  info.channels = spec.nchannels;
  info.decodedBytes = std::uint64_t(spec.width) * std::uint64_t(spec.height) * std::uint64_t(spec.nchannels) *
                      std::uint64_t(std::max<size_t>(spec.format.size(), 1));
  info.floatingPoint = spec.format.is_floating_point();
  info.focalLength35mm = std::max(0.0f, spec.get_float_attribute("Exif:FocalLengthIn35mmFilm", 0.0f));
  if (info.decodedBytes > limits.maxDecodedBytes)
    throwFileError(ErrorKind::Limit, name,
                   "image would decode to " + std::to_string(info.decodedBytes >> 20) + " MiB, more than " +
                       std::to_string(limits.maxDecodedBytes >> 20) + " MiB");
  return in;
}

template <typename T>
Image<T> loadAs(const std::filesystem::path& path, const ImageLimits& limits, OIIO::TypeDesc type, T opaque) {
  ImageInfo info;
  auto in = openChecked(path, limits, info);
  const int nc = info.channels;
  std::vector<T> raw(size_t(info.width) * size_t(info.height) * size_t(nc));
  if (!in->read_image(0, 0, 0, nc, type, raw.data()))
    throwFileError(ErrorKind::Format, path.string(), "cannot decode pixels: " + lastOiioError(in.get()));
  in->close();
  Image<T> image(info.width, info.height);
  const size_t count = size_t(info.width) * size_t(info.height);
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

template <typename T>
void saveAs(const std::filesystem::path& path, const Image<T>& image, OIIO::TypeDesc type) {
  const std::string name = path.string();
  if (image.empty()) throwFileError(ErrorKind::InvalidInput, name, "refusing to write an empty image");
  auto probe = OIIO::ImageOutput::create(name);
  if (!probe) throwFileError(ErrorKind::Io, name, "no image writer for this file type: " + lastOiioError(nullptr));
  const bool alpha = probe->supports("alpha") != 0;
  const int nc = alpha ? 4 : 3;
  std::vector<T> packed(size_t(image.width) * size_t(image.height) * size_t(nc));
  const size_t count = size_t(image.width) * size_t(image.height);
  for (size_t i = 0; i < count; ++i)
    for (int c = 0; c < nc; ++c) packed[i * size_t(nc) + size_t(c)] = image.pixels[i * 4 + size_t(c)];

  OIIO::ImageSpec spec(image.width, image.height, nc, type);
  spec.attribute("png:compressionLevel", 1);  // fast: maps are written on every bake
  spec.attribute("tiff:write_exif", 0);      // OIIO 2.4 with libtiff 4.5 fails on an empty Exif block
  auto encode = [&](OIIO::ImageOutput& out, const std::string& target) {
    if (!out.open(target, spec)) throwFileError(ErrorKind::Io, name, "cannot open for writing: " + out.geterror());
    if (!out.write_image(type, packed.data())) throwFileError(ErrorKind::Io, name, "cannot write pixels: " + out.geterror());
    if (!out.close() || out.has_error()) throwFileError(ErrorKind::Io, name, "cannot finish writing: " + out.geterror());
  };
  // The encoders whose memory output this project tests (TIFF's fails on its Exif block in OIIO 2.4).
  const std::string format = probe->format_name();
  if (probe->supports("ioproxy") && (format == "png" || format == "pnm" || format == "jpeg" || format == "bmp")) {
    // Encode to memory, then write the bytes ourselves: every write(2) is
    // checked (the encoders' own stdio writes are not, on a full disk).
    std::vector<unsigned char> encoded;
    OIIO::Filesystem::IOVecOutput proxy(encoded);
    auto out = OIIO::ImageOutput::create(name, &proxy);
    if (!out) throwFileError(ErrorKind::Io, name, "no image writer: " + lastOiioError(nullptr));
    encode(*out, name);
    out.reset();
    writeBytesAtomically(path, std::as_bytes(std::span(encoded)));
    return;
  }
  writeAtomically(path, [&](const std::filesystem::path& tmp) {
    auto out = OIIO::ImageOutput::create(name);
    if (!out) throwFileError(ErrorKind::Io, name, "no image writer: " + lastOiioError(nullptr));
    encode(*out, tmp.string());
  });
}

}  // namespace

ImageInfo probeImage(const std::filesystem::path& path, const ImageLimits& limits) {
  ImageInfo info;
  auto in = openChecked(path, limits, info);
  in->close();
  return info;
}

Image8 loadImage8(const std::filesystem::path& path, const ImageLimits& limits) {
  return loadAs<std::uint8_t>(path, limits, OIIO::TypeDesc::UINT8, std::uint8_t(255));
}

ImageF loadImageF(const std::filesystem::path& path, const ImageLimits& limits) {
  return loadAs<float>(path, limits, OIIO::TypeDesc::FLOAT, 1.0f);
}

void saveImage(const std::filesystem::path& path, const Image8& image) {
  saveAs(path, image, OIIO::TypeDesc::UINT8);
}

void saveImage(const std::filesystem::path& path, const ImageF& image) {
  saveAs(path, image, OIIO::TypeDesc::FLOAT);
}

std::vector<std::byte> encodeImage(const Image8& image, std::string_view format) {
  if (format != "png" && format != "jpeg") throw Error(ErrorKind::InvalidInput, "cannot encode images as " + std::string(format));
  if (image.empty()) throw Error(ErrorKind::InvalidInput, "refusing to encode an empty image");
  const std::string name = format == "png" ? "image.png" : "image.jpg";
  const int nc = format == "png" ? 4 : 3;
  std::vector<std::uint8_t> packed(size_t(image.width) * size_t(image.height) * size_t(nc));
  for (size_t i = 0; i < size_t(image.width) * size_t(image.height); ++i)
    for (int c = 0; c < nc; ++c) packed[i * size_t(nc) + size_t(c)] = image.pixels[i * 4 + size_t(c)];
  std::vector<unsigned char> encoded;
  OIIO::Filesystem::IOVecOutput proxy(encoded);
  auto out = OIIO::ImageOutput::create(name, &proxy);
  if (!out) throw Error(ErrorKind::Io, "no " + std::string(format) + " encoder: " + lastOiioError(nullptr));
  OIIO::ImageSpec spec(image.width, image.height, nc, OIIO::TypeDesc::UINT8);
  spec.attribute("png:compressionLevel", 3);
  spec.attribute("CompressionQuality", 90);
  if (!out->open(name, spec) || !out->write_image(OIIO::TypeDesc::UINT8, packed.data()) || !out->close() || out->has_error())
    throw Error(ErrorKind::Io, "cannot encode a " + std::string(format) + " image: " + out->geterror());
  out.reset();
  std::vector<std::byte> bytes(encoded.size());
  std::memcpy(bytes.data(), encoded.data(), encoded.size());
  return bytes;
}

}  // namespace facestyler
