// OpenImageIO, loaded when first needed. Linked directly, OIIO and the ~260
// shared libraries it brings (codecs, GDAL, OpenVDB, FFmpeg, ...) cost every
// start of every command ~0.45 s on this machine, although most commands read
// and write only PNG (image/png_codec.h). So OIIO lives in a module,
// libfacestyler_oiio.so (image/oiio_plugin.cpp), that image_io opens with
// dlopen the first time a photo or map in another format is read or written.
//
// Where it is looked for: only at $FACESTYLER_IMAGE_MODULE when that is set;
// else at the path the build put it at, then beside the executable and in
// ../lib from it.
#pragma once

#include "core/error.h"
#include "image/image.h"
#include "image/image_io.h"

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace facestyler::oiio {

inline constexpr int kApiVersion = 2;

// A failure inside the module; `message` already names the file.
struct Failure {
  ErrorKind kind = ErrorKind::Io;
  std::string message;
};

// An image to read: the file `name`, or its bytes (then `name` gives the
// format by its extension and names it in errors).
struct Source {
  std::string name;
  std::span<const std::byte> bytes;
};

// RGBA pixels to write, 8-bit or float.
struct Pixels {
  const void* data = nullptr;
  int width = 0, height = 0;
  bool isFloat = false;
};

struct EncodeSettings {
  int pngCompression = 1;
  int jpegQuality = 90;
};

struct Api {
  int version = kApiVersion;
  bool (*probe)(const Source&, const ImageLimits&, ImageInfo&, Failure&);  // sides as stored
  // Pixels as stored; `info` says the orientation (its sides as stored too).
  bool (*load8)(const Source&, const ImageLimits&, Image8&, ImageInfo& info, Failure&);
  bool (*loadF)(const Source&, const ImageLimits&, ImageF&, ImageInfo& info, Failure&);
  // Formats whose encoder writes to memory (PNG, PNM, JPEG, BMP): the bytes,
  // which the engine writes with every write checked.
  bool (*encodesToMemory)(const std::string& name);
  bool (*encode)(const std::string& name, const Pixels&, const EncodeSettings&, std::vector<std::byte>& out, Failure&);
  // Other formats (TIFF, TGA, EXR, ...): OIIO writes `target` itself.
  bool (*writeFile)(const std::string& name, const std::string& target, const Pixels&, Failure&);
};

// The module's functions, loaded once. Throws Error(Io) saying what `forFile`
// needed and why the module could not be loaded.
const Api& api(const std::string& forFile);

// Throws `f` as an Error.
[[noreturn]] void raise(const Failure& f);

}  // namespace facestyler::oiio

// The module's one exported symbol.
extern "C" const facestyler::oiio::Api* facestyler_oiio_api();
