// High-level FAPs as data: the 14 MPEG-4 visemes (FAP 1) and the six
// expressions (FAP 2) as sets of low-level FAP values, and the expansion of a
// frame into the 68 values the animation applies.
#pragma once

#include "fap/fap_file.h"

#include <array>
#include <string_view>

namespace facestyler {

using FapValues = std::array<float, kFapCount>;  // index = FAP number - 1; 1 and 2 unused

// Low-level values of viseme 0..14 / expression 0..6 at full strength (0 = neutral).
const FapValues& visemeFaps(int viseme);
const FapValues& expressionFaps(int expression);
std::string_view visemeName(int viseme);
std::string_view expressionName(int expression);

// Low-level values of `frame`: its own low-level FAPs, plus the viseme blend
// (select1 x blend/63 + select2 x (1 - blend/63)) and the expressions
// (intensity/63 each). `lowLevel` is the stream's state: masked low-level
// FAPs update it, unmasked ones keep their last value; start it at zeros.
FapValues expandFrame(const FapFrame& frame, FapValues& lowLevel);

}  // namespace facestyler
