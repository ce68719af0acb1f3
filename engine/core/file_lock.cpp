#include "core/file_lock.h"

#include "core/error.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <sys/file.h>
#include <unistd.h>

namespace facestyler {

FileLock::FileLock(const std::filesystem::path& path, const std::function<void()>& onWait) {
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throwFileError(ErrorKind::Io, path.string(), std::string("cannot open the lock file: ") + std::strerror(errno));
  int r = ::flock(fd_, LOCK_EX | LOCK_NB);
  if (r != 0 && errno == EWOULDBLOCK) {
    if (onWait) onWait();
    do r = ::flock(fd_, LOCK_EX);
    while (r != 0 && errno == EINTR);
  }
  if (r != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throwFileError(ErrorKind::Io, path.string(), "cannot lock: " + why);
  }
}

FileLock::FileLock(const std::filesystem::path& path, const std::string& heldBy) {
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throwFileError(ErrorKind::Io, path.string(), std::string("cannot open the lock file: ") + std::strerror(errno));
  int r = 0;
  do r = ::flock(fd_, LOCK_EX | LOCK_NB);
  while (r != 0 && errno == EINTR);
  if (r != 0) {
    const std::string why = errno == EWOULDBLOCK ? heldBy : "cannot lock: " + std::string(std::strerror(errno));
    ::close(fd_);
    throwFileError(ErrorKind::Io, path.string(), why);
  }
}

FileLock::~FileLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the lock
}

}  // namespace facestyler
