// The program's version: CMake's project(VERSION ...), never a commit or a date,
// so outputs stay byte-identical within a version. It is written into every
// output's metadata (the FSP's first line, glTF's asset.generator, batch.json)
// and printed by `facestyler --version`.
#pragma once

#include <string_view>

namespace facestyler {

#ifndef FACESTYLER_VERSION
#error "FACESTYLER_VERSION is defined by engine/CMakeLists.txt (project(VERSION ...))"
#endif
inline constexpr std::string_view kVersion = FACESTYLER_VERSION;
inline constexpr std::string_view kProgramName = "Face Styler";

}  // namespace facestyler
