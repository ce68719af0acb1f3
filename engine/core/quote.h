// What a message quotes of its input: the text itself if short, else its
// start and its length, so a 10 MB token makes a short message.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace facestyler {

inline constexpr size_t kMaxQuoted = 80;  // characters (bytes) of input a message repeats

// "'abc'"; past 80 bytes "'<the first 60>...' (N bytes)", never splitting a UTF-8 character.
std::string quoteInput(std::string_view text, char mark = '\'');
// The same without the marks (a path, a name that is the message's subject).
std::string excerptOf(std::string_view text, size_t limit = kMaxQuoted);

}  // namespace facestyler
