#include "fap/fap_sequencer.h"

namespace facestyler {

const FapValues& FapSequencer::values(size_t index) {
  if (stream_.frames.empty()) return current_;
  index %= stream_.frames.size();
  if (index == currentIndex_) return current_;
  if (index < next_) {  // looped or stepped back: replay from the start (unmasked FAPs carry state)
    state_ = {};
    next_ = 0;
  }
  while (next_ <= index) current_ = expandFrame(stream_.frames[next_++], state_);
  currentIndex_ = index;
  return current_;
}

}  // namespace facestyler
