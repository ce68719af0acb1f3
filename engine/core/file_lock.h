// An exclusive advisory lock (flock(2)) on a lock file, held for the object's
// lifetime. The kernel drops it when the process dies, so a killed holder
// never leaves a stale lock behind.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace facestyler {

class FileLock {
public:
  // Takes the lock on `path` (created if missing). When another process holds
  // it, calls `onWait` once and waits for it to be released.
  FileLock(const std::filesystem::path& path, const std::function<void()>& onWait);
  // Takes the lock only if it is free; otherwise throws Error(Io)
  // "<path>: <heldBy>" (e.g. "in use by another running batch").
  FileLock(const std::filesystem::path& path, const std::string& heldBy);
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  ~FileLock();

private:
  int fd_ = -1;
};

}  // namespace facestyler
