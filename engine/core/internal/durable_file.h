// Checked, durable writes: every write(2), fsync(2) and close(2) is checked and
// a failure (a full disk, a quota, an I/O error) is an Error naming the file
// and the system's reason. Used by the atomic writers and the output sets.
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string_view>

namespace facestyler {

// Writes `bytes` to a new file at `path` (replacing one there), flushes it to
// disk and closes it. Errors name `shownName` (the file the user asked for).
void writeBytesDurably(const std::filesystem::path& path, std::span<const std::byte> bytes, std::string_view shownName);

// fsync(2) of a file another writer produced (an image encoder without memory output).
void syncFile(const std::filesystem::path& path, std::string_view shownName);

// fsync(2) of a directory, so the names renamed or created in it are on disk.
void syncDirectory(const std::filesystem::path& dir);

}  // namespace facestyler
