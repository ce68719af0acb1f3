#include "core/error.h"
#include "core/quote.h"
#include "core/internal/filesystem_error.h"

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
  // A path past PATH_MAX names no file a system opens: its start and length are enough.
  std::string message = path.size() > 4096 ? excerptOf(path) : std::string(path);
  message += ": ";
  message += what;
  throw Error(kind, message);
}

Error fileSystemError(const std::filesystem::filesystem_error& e) {
  std::string where = e.path1().string();
  if (!e.path2().empty()) where += " -> " + e.path2().string();
  if (where.empty()) where = "a file";
  return Error(ErrorKind::Io, where + ": " + e.code().message());
}

}  // namespace facestyler
