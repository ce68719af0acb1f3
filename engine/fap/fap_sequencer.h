// Frame by frame through a FAP stream: the values of each frame, expanded
// from its high-level FAPs, with the state that unmasked FAPs carry between
// frames. The player's per-frame CPU work, shared by every program that plays.
#pragma once

#include "fap/fap_file.h"
#include "fap/high_level.h"

#include <cstddef>

namespace facestyler {

class FapSequencer {
public:
  explicit FapSequencer(const FapStream& stream) : stream_(stream) {}
  const FapValues& values(size_t index);  // cached per frame index

private:
  const FapStream& stream_;
  FapValues state_{};
  FapValues current_{};
  size_t next_ = 0;
  size_t currentIndex_ = size_t(-1);
};

}  // namespace facestyler
