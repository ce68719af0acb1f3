// Where text that arrives in pieces (a chatbot's tokens) is cut to be
// synthesised: at the end of a sentence, of a phrase (a comma, a colon, a
// dash), or, when the sound is about to run out, after any whole word.
#pragma once

#include <cstddef>
#include <string_view>

namespace facestyler::live {

enum class CutAt { Sentence, Phrase, Word };

inline constexpr size_t kMaxPhraseWords = 24;  // a longer run without a boundary is cut at a word

// The length of the prefix of `text` to synthesise now (its boundary and the
// spaces after it included), or 0 for none yet. A boundary is a mark
// followed by a space, or a mark ending `text` that cannot be the start of
// a number ("3." may become "3.5"). `ended`: no more text comes, all of it.
size_t cutPoint(std::string_view text, bool ended, CutAt at);

// True if `text` holds nothing to say (only spaces).
bool blank(std::string_view text);

}  // namespace facestyler::live
