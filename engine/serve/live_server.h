// The live head with no display (facestyler serve): frame after frame, the
// control channel's messages acted on, the head rendered offscreen and
// written with the sound it says, as it says it, to a file or a pipe:
// fragmented MP4 (H.264 + AAC, readable while it is written) or raw frames
// and PCM in NUT for a media server. The clock is the frame count (frame n
// shows the sound at n / fps), paced to the wall clock so that clients hear
// their lines when they ask for them.
#pragma once

#include "fap/high_level.h"

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

namespace facestyler::gpu {
class Context;
}
namespace facestyler::live {
class LiveHead;
}
namespace facestyler {
class TalkingHead;
}

namespace facestyler::serve {

class ControlSession;

struct LiveServerOptions {
  std::filesystem::path output;    // "-": standard output
  std::string container = "fmp4";  // or "nut"
  int width = 640, height = 480, fps = 25, crf = 23;
  int sampleRate = 22050;                   // the head's speech session must sound through a ManualSink at this rate
  bool realtime = true;                     // frames paced to the wall clock (else as fast as they render)
  double seconds = 0.0;                     // stop after this long (0: until a client quits or the channel closes)
  const std::atomic<bool>* stop = nullptr;  // set (a signal): the stream ends cleanly
  std::function<void(const std::string&)> note;
  // Tests: before each frame (false ends the stream), and what it showed.
  std::function<bool(size_t frame, live::LiveHead& head)> script;
  std::function<void(size_t frame, const FapValues& values)> shown;
  // Over the head's own values each frame (a live track's FAPs), before they are shown.
  std::function<void(size_t frame, FapValues& values)> overlay;
};

struct LiveServerStats {
  size_t frames = 0;
  double seconds = 0.0;        // wall time
  size_t lateFrames = 0;       // realtime: frames rendered after their time had passed
  double worstLateness = 0.0;  // seconds
};

// Runs until `control` (if any) says quit or its standard input closes,
// options.seconds pass, options.stop is set or the script ends. Throws
// Error naming the output if it cannot be written.
LiveServerStats serveLive(gpu::Context& ctx, TalkingHead& scene, live::LiveHead& head, ControlSession* control,
                          const LiveServerOptions& options);

}  // namespace facestyler::serve
