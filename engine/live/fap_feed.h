// FAP frames that arrive while the head plays (the control channel's "fap",
// for MPEG-4 clients): each message a FAP file, or frames alone in its
// syntax, played at its frame rate from when it arrives, after what came
// before. The FAPs they set take over from the head's own (speech, idle),
// blended in and, 0.2 s after the last frame, out again over 150 ms.
#pragma once

#include "fap/fap_file.h"
#include "fap/high_level.h"

#include <array>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

namespace facestyler::live {

class FapFeed {
public:
  // Frames in a FAP file's syntax: a whole file (its header first: "2.1 name
  // fps frames") or mask and value lines alone, at the rate of the last
  // header (25 fps before any). Throws Error naming `source` and the line.
  // `tag` is reported when its last frame has been shown.
  void push(std::string_view text, const std::string& source, const std::string& tag, double seconds);
  // The frame due at `seconds` over `values`.
  void apply(FapValues& values, double seconds);
  bool playing() const { return !frames_.empty() || weight_ > 0.0f; }
  std::vector<std::string> takeFinished();
  size_t queued() const { return frames_.size(); }

private:
  struct Timed {
    FapFrame frame;
    double due = 0.0;
    std::string tag;  // on a message's last frame
  };
  std::deque<Timed> frames_;
  double fps_ = 25.0;
  double lastDue_ = -1.0;
  FapValues state_{};  // the feed's low-level values (unmasked FAPs keep theirs)
  FapValues shown_{};
  std::array<bool, kFapCount> set_{};  // FAPs the feed has set since it began
  double lastShown_ = -1.0;            // when its last frame was shown
  float weight_ = 0.0f;
  double lastApply_ = -1.0;
  std::vector<std::string> finished_;
};

}  // namespace facestyler::live
