// A built-in FAP stream of a talking head: visemes blended in sequence,
// expressions rising and fading, blinks, eye and head movements. The default
// for the benchmark (952 frames, as the thesis measured) and the demo.
#pragma once

#include "fap/fap_file.h"

namespace facestyler {

FapStream syntheticTalkStream(size_t frames = 952, double fps = 25.0);

}  // namespace facestyler
