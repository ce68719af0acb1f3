#include "image/image_io.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/input_file.h"
#include "image/oiio_module.h"
#include "image/png_codec.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <span>
#include <string>

namespace facestyler {
namespace {


// PNG by its first bytes, whatever its name says.
bool isPngFile(const std::filesystem::path& path) {
  checkInputFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throwFileError(ErrorKind::Io, path.string(), "cannot open for reading");
  std::byte head[8] = {};
  in.read(reinterpret_cast<char*>(head), sizeof(head));
  return in.gcount() == sizeof(head) && hasPngSignature(head);
}

bool hasPngExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".png";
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

constexpr int kBakePngLevel = 1;    // fast: maps are written on every bake
constexpr int kExportPngLevel = 3;  // smaller, for files that travel

}  // namespace

ImageInfo probeImage(const std::filesystem::path& path, const ImageLimits& limits) {
  const std::string name = path.string();
  if (isPngFile(path)) {
    const PngHeader h = readPngHeader(name, {}, limits);
    if (!h.hasExif) return h.info;  // else OIIO reads the focal length from the Exif block
  }
  ImageInfo info;
  oiio::Failure failure;
  if (!oiio::api(name).probe({name, {}}, limits, info, failure)) oiio::raise(failure);
  return info;
}

Image8 loadImage8(const std::filesystem::path& path, const ImageLimits& limits) {
  const std::string name = path.string();
  if (isPngFile(path)) return decodePng8(name, {}, limits);
  Image8 image;
  oiio::Failure failure;
  if (!oiio::api(name).load8({name, {}}, limits, image, failure)) oiio::raise(failure);
  return image;
}

ImageF loadImageF(const std::filesystem::path& path, const ImageLimits& limits) {
  const std::string name = path.string();
  if (isPngFile(path)) return decodePngF(name, {}, limits);
  ImageF image;
  oiio::Failure failure;
  if (!oiio::api(name).loadF({name, {}}, limits, image, failure)) oiio::raise(failure);
  return image;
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
  if (!in || !in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size)) || in.gcount() != std::streamsize(size))
    throwFileError(ErrorKind::Io, path.string(), "cannot read the whole file");
  return bytes;
}

Image8 decodeImage8(std::span<const std::byte> bytes, const std::string& name, const ImageLimits& limits) {
  if (bytes.empty()) throwFileError(ErrorKind::Format, name, "no image data");
  if (hasPngSignature(bytes)) return decodePng8(name, bytes, limits);
  Image8 image;
  oiio::Failure failure;
  if (!oiio::api(name).load8({name, bytes}, limits, image, failure)) oiio::raise(failure);
  return image;
}

void saveImage(const std::filesystem::path& path, const Image8& image) {
  if (image.empty()) throwFileError(ErrorKind::InvalidInput, path.string(), "refusing to write an empty image");
  if (hasPngExtension(path)) {
    writeBytesAtomically(path, encodePng(image, true, kBakePngLevel));
    return;
  }
  saveThroughModule(path, pixelsOf(image));
}

void saveImage(const std::filesystem::path& path, const ImageF& image) {
  if (image.empty()) throwFileError(ErrorKind::InvalidInput, path.string(), "refusing to write an empty image");
  saveThroughModule(path, pixelsOf(image));
}

std::vector<std::byte> encodeImage(const Image8& image, std::string_view format) {
  if (format != "png" && format != "jpeg") throw Error(ErrorKind::InvalidInput, "cannot encode images as " + std::string(format));
  if (image.empty()) throw Error(ErrorKind::InvalidInput, "refusing to encode an empty image");
  if (format == "png") return encodePng(image, true, kExportPngLevel);
  std::vector<std::byte> bytes;
  oiio::Failure failure;
  if (!oiio::api("image.jpg").encode("image.jpg", pixelsOf(image), oiio::EncodeSettings{}, bytes, failure))
    oiio::raise(failure);
  return bytes;
}

}  // namespace facestyler
