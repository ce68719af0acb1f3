#include "live/internal/phrases.h"

#include <string_view>

namespace facestyler::live {

namespace {

bool space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool digit(char c) { return c >= '0' && c <= '9'; }

// The length of a boundary mark at `i` (UTF-8 for the wide ones), 0 if none.
size_t markAt(std::string_view text, size_t i, CutAt at) {
  constexpr std::string_view kSentence[] = {".", "!", "?", "\n", "\xE3\x80\x82", "\xEF\xBC\x81", "\xEF\xBC\x9F"};
  constexpr std::string_view kPhrase[] = {",",           ";", ":", "\xE2\x80\x94", "\xE2\x80\x93", "\xEF\xBC\x8C",
                                          "\xE3\x80\x81"};
  for (std::string_view m : kSentence)
    if (text.substr(i, m.size()) == m) return m.size();
  if (at != CutAt::Sentence)
    for (std::string_view m : kPhrase)
      if (text.substr(i, m.size()) == m) return m.size();
  return 0;
}

size_t withSpaces(std::string_view text, size_t end) {
  while (end < text.size() && space(text[end])) ++end;
  return end;
}

}  // namespace

bool blank(std::string_view text) {
  for (char c : text)
    if (!space(c)) return false;
  return true;
}

size_t cutPoint(std::string_view text, bool ended, CutAt at) {
  if (blank(text)) return ended ? text.size() : 0;
  if (ended) return text.size();
  size_t words = 0, lastWordEnd = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    if (space(text[i]) && i > 0 && !space(text[i - 1])) ++words, lastWordEnd = i;
    const size_t m = markAt(text, i, at);
    if (!m || blank(text.substr(0, i))) continue;
    const size_t end = i + m;
    if (end < text.size()) {
      if (space(text[end]) || text[i] == '\n') return withSpaces(text, end);
    } else if (!(text[i] == '.' || text[i] == ',' || text[i] == ':') || !digit(text[i - 1])) {
      return end;  // a mark ending the text ("Hello." but not "3." or "1,")
    }
  }
  if (lastWordEnd && (at == CutAt::Word || words >= kMaxPhraseWords)) return withSpaces(text, lastWordEnd);
  return 0;
}

}  // namespace facestyler::live
