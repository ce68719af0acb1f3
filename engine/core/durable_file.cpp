#include "core/internal/durable_file.h"

#include "core/error.h"
#include "core/internal/fault_injection.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <unistd.h>

namespace facestyler {
namespace {

std::string reason() { return std::strerror(errno); }

class Fd {
public:
  explicit Fd(int fd) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  // Closes and reports close(2)'s result (deferred write errors show up here on some file systems).
  int close() {
    const int r = ::close(fd_);
    fd_ = -1;
    return r;
  }

private:
  int fd_;
};

}  // namespace

void writeBytesDurably(const std::filesystem::path& path, std::span<const std::byte> bytes,
                       std::string_view shownName) {
  Fd fd(::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
  if (fd.get() < 0) throwFileError(ErrorKind::Io, shownName, "cannot open for writing: " + reason());
  auto writeAll = [&](std::span<const std::byte> part) {
    while (!part.empty()) {
      const ssize_t n = ::write(fd.get(), part.data(), std::min<size_t>(part.size(), size_t(1) << 20));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0)
        throwFileError(ErrorKind::Io, shownName,
                       "cannot write: " + (n < 0 ? reason() : std::string("nothing written")));
      part = part.subspan(size_t(n));
    }
  };
  writeAll(bytes.first(bytes.size() / 2));
  faultPoint("write", shownName);  // half written: where a killed or starved write leaves a truncated file
  writeAll(bytes.subspan(bytes.size() / 2));
  faultPoint("fsync", shownName);
  if (::fsync(fd.get()) != 0) throwFileError(ErrorKind::Io, shownName, "cannot flush to disk: " + reason());
  if (fd.close() != 0) throwFileError(ErrorKind::Io, shownName, "cannot close: " + reason());
}

void syncFile(const std::filesystem::path& path, std::string_view shownName) {
  Fd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0) throwFileError(ErrorKind::Io, shownName, "cannot reopen to flush: " + reason());
  faultPoint("fsync", shownName);
  if (::fsync(fd.get()) != 0) throwFileError(ErrorKind::Io, shownName, "cannot flush to disk: " + reason());
}

void syncDirectory(const std::filesystem::path& dir) {
  const std::filesystem::path d = dir.empty() ? std::filesystem::path(".") : dir;
  Fd fd(::open(d.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (fd.get() < 0) throwFileError(ErrorKind::Io, d.string(), "cannot open the folder to flush it: " + reason());
  if (::fsync(fd.get()) != 0 && errno != EINVAL)  // EINVAL: a file system without directory sync
    throwFileError(ErrorKind::Io, d.string(), "cannot flush the folder to disk: " + reason());
}

}  // namespace facestyler
