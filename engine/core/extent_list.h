// Sizes written as "WIDTHxHEIGHT[,WIDTHxHEIGHT...]" (window and frame sizes
// of the benches): one parser, one set of limits for every program.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace facestyler {

struct TextExtent {
  uint32_t width = 0, height = 0;
};

inline constexpr uint32_t kMinTextExtent = 16, kMaxTextExtent = 16384;

// Throws Error(InvalidInput) "'<cell>' is not a size WIDTHxHEIGHT (16 to 16384
// each)" for the first bad entry (quoted to 80 characters); an empty list is
// an empty vector.
std::vector<TextExtent> parseExtentList(std::string_view list);

}  // namespace facestyler
