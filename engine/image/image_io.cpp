#include "image/image_io.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/input_file.h"
#include "image/internal/oiio_module.h"
#include "image/internal/jpeg_codec.h"
#include "image/internal/orientation.h"
#include "image/png_codec.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>
#include <span>
#include <string>

namespace facestyler {
namespace {

enum class Codec { Png, Jpeg, Other };

Codec codecOf(std::span<const std::byte> head) {
  if (hasPngSignature(head)) return Codec::Png;
  if (hasJpegSignature(head)) return Codec::Jpeg;
  return Codec::Other;
}

// The codec by the file's first bytes, whatever its name says.
Codec codecOfFile(const std::filesystem::path& path) {
  checkInputFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throwFileError(ErrorKind::Io, path.string(), "cannot open for reading");
  std::byte head[8] = {};
  in.read(reinterpret_cast<char*>(head), sizeof(head));
  return codecOf(std::span(head, size_t(in.gcount())));
}

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

ImageInfo upright(ImageInfo info) {
  if (swapsSides(info.orientation)) std::swap(info.width, info.height);
  return info;
}

template <typename T>
oiio::Pixels pixelsOf(const Image<T>& image) {
  return {image.pixels.data(), image.width, image.height, std::is_same_v<T, float>};
}

void saveThroughModule(const std::filesystem::path& path, const oiio::Pixels& pixels) {
  const std::string name = path.string();
  const oiio::Api& api = oiio::api(name);
  oiio::Failure failure;
  if (api.encodesToMemory(name)) {
    // Encode to memory, then write the bytes ourselves: every write(2) is
    // checked (the encoders' own stdio writes are not, on a full disk).
    std::vector<std::byte> bytes;
    if (!api.encode(name, pixels, oiio::EncodeSettings{}, bytes, failure)) oiio::raise(failure);
    writeBytesAtomically(path, bytes);
    return;
  }
  writeAtomically(path, [&](const std::filesystem::path& tmp) {
    if (!api.writeFile(name, tmp.string(), pixels, failure)) oiio::raise(failure);
  });
}

// Binary PPM (P6): a text header and the RGB bytes, no coding at all; the
// FAE's own format for maps, written on every bake.
std::vector<std::byte> ppmBytes(const Image8& image) {
  const std::string header = "P6\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n255\n";
  std::vector<std::byte> bytes(header.size() + size_t(image.width) * size_t(image.height) * 3);
  std::memcpy(bytes.data(), header.data(), header.size());
  std::byte* out = bytes.data() + header.size();
  const size_t count = size_t(image.width) * size_t(image.height);
  for (size_t i = 0; i < count; ++i) std::memcpy(out + i * 3, image.pixels.data() + i * 4, 3);
  return bytes;
}

// 8-bit pixels from `source` (a file, or bytes when not empty), upright.
Image8 load8(const std::string& name, std::span<const std::byte> bytes, Codec codec, const ImageLimits& limits) {
  if (codec == Codec::Png) return decodePng8(name, bytes, limits);
  if (codec == Codec::Jpeg) {
    JpegHeader h;
    if (auto image = decodeJpeg8IfDecodable(name, bytes, limits, h))
      return applyOrientation(std::move(*image), h.info.orientation);
  }
  Image8 image;
  ImageInfo info;
  oiio::Failure failure;
  if (!oiio::api(name).load8({name, bytes}, limits, image, info, failure)) oiio::raise(failure);
  return applyOrientation(std::move(image), info.orientation);
}

constexpr int kBakePngLevel = 1;    // fast: maps are written on every bake
constexpr int kExportPngLevel = 3;  // smaller, for files that travel

}  // namespace

ImageInfo probeImage(const std::filesystem::path& path, const ImageLimits& limits) {
  const std::string name = path.string();
  const Codec codec = codecOfFile(path);
  if (codec == Codec::Png) {
    const PngHeader h = readPngHeader(name, {}, limits);
    if (!h.hasExif) return h.info;  // else OIIO reads the Exif block
  }
  if (codec == Codec::Jpeg) {
    const JpegHeader h = readJpegHeader(name, {}, limits);
    if (h.decodable) return upright(h.info);
  }
  ImageInfo info;
  oiio::Failure failure;
  if (!oiio::api(name).probe({name, {}}, limits, info, failure)) oiio::raise(failure);
  return upright(info);
}

Image8 loadImage8(const std::filesystem::path& path, const ImageLimits& limits) {
  const Codec codec = codecOfFile(path);
  return load8(path.string(), {}, codec, limits);
}

ImageF loadImageF(const std::filesystem::path& path, const ImageLimits& limits) {
  const std::string name = path.string();
  const Codec codec = codecOfFile(path);
  if (codec == Codec::Png) return decodePngF(name, {}, limits);
  if (codec == Codec::Jpeg) {  // 8 bits a channel in the file: the 8-bit path, widened
    const Image8 image = load8(name, {}, codec, limits);
    ImageF f(image.width, image.height);
    for (size_t i = 0; i < image.pixels.size(); ++i) f.pixels[i] = float(image.pixels[i]) / 255.0f;
    return f;
  }
  ImageF image;
  ImageInfo info;
  oiio::Failure failure;
  if (!oiio::api(name).loadF({name, {}}, limits, image, info, failure)) oiio::raise(failure);
  return applyOrientation(std::move(image), info.orientation);
}

std::vector<std::byte> readImageFile(const std::filesystem::path& path, std::uint64_t maxBytes) {
  checkInputFile(path);
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) throwFileError(ErrorKind::Io, path.string(), "cannot read: " + ec.message());
  if (size > maxBytes)
    throwFileError(ErrorKind::Limit, path.string(), "file is larger than " + std::to_string(maxBytes >> 20) + " MiB");
  std::vector<std::byte> bytes(size);
  std::ifstream in(path, std::ios::binary);
  if (!in || !in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size)) ||
      in.gcount() != std::streamsize(size))
    throwFileError(ErrorKind::Io, path.string(), "cannot read the whole file");
  return bytes;
}

Image8 decodeImage8(std::span<const std::byte> bytes, const std::string& name, const ImageLimits& limits) {
  if (bytes.empty()) throwFileError(ErrorKind::Format, name, "no image data");
  return load8(name, bytes, codecOf(bytes), limits);
}

void saveImage(const std::filesystem::path& path, const Image8& image) {
  if (image.empty()) throwFileError(ErrorKind::InvalidInput, path.string(), "refusing to write an empty image");
  const std::string ext = lowerExtension(path);
  if (ext == ".png") {
    writeBytesAtomically(path, encodePng(image, true, kBakePngLevel));
    return;
  }
  if (ext == ".ppm") {
    writeBytesAtomically(path, ppmBytes(image));
    return;
  }
  saveThroughModule(path, pixelsOf(image));
}

void saveImage(const std::filesystem::path& path, const ImageF& image) {
  if (image.empty()) throwFileError(ErrorKind::InvalidInput, path.string(), "refusing to write an empty image");
  saveThroughModule(path, pixelsOf(image));
}

std::vector<std::byte> encodeImage(const Image8& image, std::string_view format) {
  if (format != "png" && format != "jpeg")
    throw Error(ErrorKind::InvalidInput, "cannot encode images as " + std::string(format));
  if (image.empty()) throw Error(ErrorKind::InvalidInput, "refusing to encode an empty image");
  if (format == "png") return encodePng(image, true, kExportPngLevel);
  std::vector<std::byte> bytes;
  oiio::Failure failure;
  if (!oiio::api("image.jpg").encode("image.jpg", pixelsOf(image), oiio::EncodeSettings{}, bytes, failure))
    oiio::raise(failure);
  return bytes;
}

}  // namespace facestyler
