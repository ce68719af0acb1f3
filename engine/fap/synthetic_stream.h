// A built-in FAP stream of a talking head: visemes blended in sequence,
// expressions rising and fading, blinks, eye and head movements. The default
// for the benchmark (as long as the thesis's FAP file) and the demo.
#pragma once

#include "fap/fap_file.h"

namespace facestyler {

// The length of the FAP file the thesis measured its frame rates with (5.4).
inline constexpr size_t kThesisStreamFrames = 952;

FapStream syntheticTalkStream(size_t frames = kThesisStreamFrames, double fps = 25.0);

}  // namespace facestyler
