#include "core/atomic_file.h"

#include "core/error.h"

#include <atomic>
#include <fstream>
#include <system_error>
#include <unistd.h>

namespace facestyler {

std::filesystem::path temporaryPathFor(const std::filesystem::path& destination) {
  static std::atomic<unsigned> counter{0};
  std::filesystem::path name = "." + destination.stem().string() + ".tmp-" +
                               std::to_string(::getpid()) + "-" + std::to_string(counter++) +
                               destination.extension().string();
  return destination.parent_path() / name;
}

void writeAtomically(const std::filesystem::path& destination,
                     const std::function<void(const std::filesystem::path&)>& write) {
  const std::filesystem::path tmp = temporaryPathFor(destination);
  try {
    write(tmp);
    std::error_code ec;
    std::filesystem::rename(tmp, destination, ec);
    if (ec) throwFileError(ErrorKind::Io, destination.string(), "cannot rename into place: " + ec.message());
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
}

void writeFileAtomically(const std::filesystem::path& destination, std::string_view contents) {
  writeAtomically(destination, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throwFileError(ErrorKind::Io, destination.string(), "cannot open for writing");
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) throwFileError(ErrorKind::Io, destination.string(), "write failed");
  });
}

}  // namespace facestyler
