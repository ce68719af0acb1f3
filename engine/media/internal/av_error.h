// FFmpeg error codes as facestyler::Error, naming the file.
#pragma once

#include <filesystem>
#include <string_view>

namespace facestyler::media {

[[noreturn]] void throwAvError(const std::filesystem::path& path, std::string_view what, int code);
// Throws unless code >= 0.
inline void checkAv(int code, const std::filesystem::path& path, std::string_view what) {
  if (code < 0) throwAvError(path, what, code);
}

}  // namespace facestyler::media
