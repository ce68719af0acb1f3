// Atomic output: every file the engine writes goes to a temporary file in the
// destination's directory and is renamed over the destination only once it is
// complete, so a failed run never leaves a half-written file or damages a
// previous good one.
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

namespace facestyler {

// A temporary path next to `destination`, keeping its extension (image writers
// choose the format by extension): "dir/.name.tmp-<pid>-<n>.ext".
std::filesystem::path temporaryPathFor(const std::filesystem::path& destination);

// Calls `write(tmpPath)`; on success renames tmpPath over `destination`,
// on any exception removes tmpPath and rethrows.
void writeAtomically(const std::filesystem::path& destination,
                     const std::function<void(const std::filesystem::path&)>& write);

// Writes text or bytes atomically.
void writeFileAtomically(const std::filesystem::path& destination, std::string_view contents);

}  // namespace facestyler
