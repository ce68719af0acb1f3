#include "core/extent_list.h"

#include "core/error.h"
#include "core/quote.h"

#include <charconv>
#include <string>

namespace facestyler {

namespace {

bool side(std::string_view s, uint32_t& out) {
  if (s.empty() || s.size() > 6) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && out >= kMinTextExtent && out <= kMaxTextExtent;
}

}  // namespace

std::vector<TextExtent> parseExtentList(std::string_view list) {
  std::vector<TextExtent> out;
  size_t at = 0;
  while (at < list.size()) {
    const size_t end = std::min(list.find(',', at), list.size());
    const std::string_view cell = list.substr(at, end - at);
    at = end + 1;
    if (cell.empty()) continue;
    const size_t x = cell.find('x');
    TextExtent e;
    if (x == std::string_view::npos || !side(cell.substr(0, x), e.width) || !side(cell.substr(x + 1), e.height)) {
      throw Error(ErrorKind::InvalidInput, quoteInput(cell) + " is not a size WIDTHxHEIGHT (" +
                                               std::to_string(kMinTextExtent) + " to " +
                                               std::to_string(kMaxTextExtent) + " each)");
    }
    out.push_back(e);
  }
  return out;
}

}  // namespace facestyler
