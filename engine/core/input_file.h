// The one check before any input file is opened: it exists and is a regular
// file (a FIFO would block the open for ever, a device would never end, a
// folder cannot be read). Symbolic links are followed.
#pragma once

#include <filesystem>

namespace facestyler {

// Throws Error(Io) "<path>: no such file" / "cannot be read: <why>" (a loop
// of symbolic links, a folder it may not enter) / "is a directory" / "is not
// a regular file (a FIFO, device or socket)".
void checkInputFile(const std::filesystem::path& path);

}  // namespace facestyler
