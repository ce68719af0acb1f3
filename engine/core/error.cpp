#include "core/error.h"

namespace facestyler {

std::string_view toString(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::Io: return "I/O error";
    case ErrorKind::Format: return "format error";
    case ErrorKind::Limit: return "limit exceeded";
    case ErrorKind::InvalidInput: return "invalid input";
    case ErrorKind::NoVulkan: return "no Vulkan";
    case ErrorKind::MissingFeature: return "missing Vulkan feature";
    case ErrorKind::Vulkan: return "Vulkan error";
    case ErrorKind::Validation: return "validation error";
  }
  return "error";
}

void throwFileError(ErrorKind kind, std::string_view path, std::string_view what) {
  std::string message(path);
  message += ": ";
  message += what;
  throw Error(kind, message);
}

}  // namespace facestyler
