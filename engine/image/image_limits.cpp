#include "core/error.h"
#include "image/image_io.h"

#include <algorithm>
#include <string>

namespace facestyler {

void checkImageLimits(const std::string& name, std::uint64_t width, std::uint64_t height, std::uint64_t decodedBytes,
                      const ImageLimits& limits) {
  if (width == 0 || height == 0) throwFileError(ErrorKind::Format, name, "image has no pixels");
  if (width > std::uint64_t(limits.maxSide) || height > std::uint64_t(limits.maxSide))
    throwFileError(ErrorKind::Limit, name,
                   "image is " + std::to_string(width) + "x" + std::to_string(height) + ", more than " +
                       std::to_string(limits.maxSide) + " pixels on a side");
  decodedBytes = std::max(decodedBytes, width * height * 4);  // (sides <= maxSide: no overflow)
  if (decodedBytes > limits.maxDecodedBytes)
    throwFileError(ErrorKind::Limit, name,
                   "image would decode to " + std::to_string(decodedBytes >> 20) + " MiB, more than " +
                       std::to_string(limits.maxDecodedBytes >> 20) + " MiB");
}

}  // namespace facestyler
