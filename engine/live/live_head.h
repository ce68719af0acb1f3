// A head that other programs drive as it plays: what it says (the speech
// session, idle between lines), FAP frames sent to it, and where it looks.
// One call a frame gives the values to show; the viewer and the headless
// server (facestyler serve) each hold one.
#pragma once

#include "fap/high_level.h"
#include "live/fap_feed.h"
#include "live/gaze.h"
#include "live/speech_session.h"

namespace facestyler::live {

class LiveHead {
public:
  explicit LiveHead(SpeechSession speech) : speech_(std::move(speech)) {}

  SpeechSession& speech() { return speech_; }
  const SpeechSession& speech() const { return speech_; }
  Gaze& gaze() { return gaze_; }
  FapFeed& feed() { return feed_; }

  // The values at `seconds` (the frame clock): the speech session's, then the
  // FAP frames sent, then the gaze, `camera*` (degrees, as the orbit camera)
  // where it looks at the camera.
  const FapValues& values(double seconds, double cameraYawDegrees, double cameraPitchDegrees) {
    out_ = speech_.values(seconds);
    over(out_, seconds, cameraYawDegrees, cameraPitchDegrees);
    return out_;
  }
  // The FAP frames sent and the gaze over other values (a FAP file playing).
  void over(FapValues& values, double seconds, double cameraYawDegrees, double cameraPitchDegrees) {
    feed_.apply(values, seconds);
    gaze_.apply(values, seconds, cameraYawDegrees, cameraPitchDegrees);
  }

private:
  SpeechSession speech_;
  Gaze gaze_;
  FapFeed feed_;
  FapValues out_{};
};

}  // namespace facestyler::live
