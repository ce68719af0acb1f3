// Atomic output: every file the engine writes goes to a temporary file in the
// destination's directory, is flushed to disk (fsync), and is renamed over the
// destination only once it is complete; the folder is flushed after the
// rename. A failed run never leaves a half-written file or damages a previous
// good one, and every write error (a full disk, a quota) is reported with the
// file's name. Sets of files that must change together use core/output_set.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

namespace facestyler {

// A temporary path next to `destination`, keeping its extension (image writers
// choose the format by extension): "dir/.name.tmp-<pid>-<n>.ext".
std::filesystem::path temporaryPathFor(const std::filesystem::path& destination);

// Calls `write(tmpPath)`, flushes tmpPath to disk, then renames it over
// `destination`; on any exception removes tmpPath and rethrows.
void writeAtomically(const std::filesystem::path& destination,
                     const std::function<void(const std::filesystem::path&)>& write);

// Writes text or bytes atomically, each write(2) checked.
void writeFileAtomically(const std::filesystem::path& destination, std::string_view contents);
void writeBytesAtomically(const std::filesystem::path& destination, std::span<const std::byte> bytes);

// Files that belong together and reference each other (a project and its
// masks): each is written complete to a temporary first, and commit() renames
// them all into place at the end, the last added last (the file that names
// the others). A batch destroyed uncommitted removes its temporaries, so a
// failure leaves every destination as it was.
class FileBatch {
public:
  FileBatch() = default;
  FileBatch(const FileBatch&) = delete;
  FileBatch& operator=(const FileBatch&) = delete;
  ~FileBatch();
  // Calls `write(tmp)` to write `destination`'s contents to a temporary
  // (durably, e.g. with writeFileAtomically or saveImage on tmp); the file
  // joins the batch only if that succeeds.
  void write(const std::filesystem::path& destination, const std::function<void(const std::filesystem::path&)>& write);
  void commit();

private:
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> files_;  // temporary, destination
};

}  // namespace facestyler
