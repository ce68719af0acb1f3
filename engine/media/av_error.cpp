#include "media/internal/av_error.h"

#include "core/error.h"

extern "C" {
#include <libavutil/error.h>
}

#include <string>

namespace facestyler::media {

void throwAvError(const std::filesystem::path& path, std::string_view what, int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  const ErrorKind kind =
      code == AVERROR(ENOENT) || code == AVERROR(EACCES) || code == AVERROR(ENOSPC) || code == AVERROR(EIO)
          ? ErrorKind::Io
          : (code == AVERROR_INVALIDDATA ? ErrorKind::Format : ErrorKind::InvalidInput);
  throwFileError(kind, path.string(), std::string(what) + ": " + text);
}

}  // namespace facestyler::media
