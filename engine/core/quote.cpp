#include "core/quote.h"

namespace facestyler {

namespace {

// The longest prefix of `text` of at most `n` bytes that ends between UTF-8 characters.
std::string_view head(std::string_view text, size_t n) {
  if (text.size() <= n) return text;
  while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
  return text.substr(0, n);
}

}  // namespace

std::string excerptOf(std::string_view text, size_t limit) {
  if (text.size() <= limit) return std::string(text);
  return std::string(head(text, limit * 3 / 4)) + "... (" + std::to_string(text.size()) + " bytes)";
}

std::string quoteInput(std::string_view text, char mark) {
  if (text.size() <= kMaxQuoted) return mark + std::string(text) + mark;
  return mark + std::string(head(text, kMaxQuoted * 3 / 4)) + "..." + mark + " (" + std::to_string(text.size()) +
         " bytes)";
}

}  // namespace facestyler
