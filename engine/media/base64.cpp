#include "media/base64.h"

#include "core/error.h"

extern "C" {
#include <libavutil/base64.h>
}

#include <climits>

namespace facestyler {

std::vector<uint8_t> decodeBase64(std::string_view text, const std::string& what) {
  if (text.size() > size_t(INT_MAX) / 2) throw Error(ErrorKind::Limit, what + ": too long to decode");
  std::string padded(text);
  while (padded.size() % 4) padded += '=';  // unpadded is fine too
  std::vector<uint8_t> out(AV_BASE64_DECODE_SIZE(padded.size()));
  const int n = av_base64_decode(out.data(), padded.c_str(), int(out.size()));
  if (n < 0) throw Error(ErrorKind::Format, what + ": not base64");
  out.resize(size_t(n));
  return out;
}

}  // namespace facestyler
