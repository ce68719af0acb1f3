// Base64 (RFC 4648) to bytes, by FFmpeg's libavutil: sound sent inside a
// control message. Throws Error (Format) naming `what` if it does not decode.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace facestyler {

std::vector<uint8_t> decodeBase64(std::string_view text, const std::string& what);

}  // namespace facestyler
