#include "core/input_file.h"

#include "core/error.h"

namespace facestyler {

void checkInputFile(const std::filesystem::path& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
    throwFileError(ErrorKind::Io, path.string(), "cannot be read: " + ec.message());  // a loop of links, no access
  if (ec || !std::filesystem::exists(status)) throwFileError(ErrorKind::Io, path.string(), "no such file");
  if (std::filesystem::is_directory(status)) throwFileError(ErrorKind::Io, path.string(), "is a directory");
  if (!std::filesystem::is_regular_file(status))
    throwFileError(ErrorKind::Io, path.string(), "is not a regular file (a FIFO, device or socket)");
}

}  // namespace facestyler
