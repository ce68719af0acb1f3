// The benches that measure the viewer run it as its own process.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace facestyler::bench {

// FACESTYLER_VIEWER, else the viewer the build put beside this program; the
// error names `who` (the bench that needs it).
std::filesystem::path viewerPath(const std::string& who);

// Runs args[0] (searched in PATH) with args and waits: its exit status, or
// 128 + the signal that ended it.
int runProgram(const std::vector<std::string>& args, const std::string& who);

}  // namespace facestyler::bench
