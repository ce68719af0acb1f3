// A std::filesystem::filesystem_error as an Io Error naming its path(s):
// "<path>: <why>" ("a -> b: <why>" for two), not the library's "filesystem
// error: cannot ...: <why> [a]". The programs' last catch uses it.
#pragma once

#include "core/error.h"

#include <filesystem>

namespace facestyler {

Error fileSystemError(const std::filesystem::filesystem_error& e);

}  // namespace facestyler
