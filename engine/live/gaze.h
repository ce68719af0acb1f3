// Where the head looks when told (the control channel's "look"): a direction
// held, the camera followed, or the head's own idle gaze. The eyes turn
// first and far (a quick approach), the head follows slowly with a part of
// the turn and whatever the eyes cannot reach; a change blends in, never jumps.
#pragma once

#include "fap/high_level.h"

namespace facestyler::live {

class Gaze {
public:
  enum class Mode { Idle, Fixed, Camera };
  // Degrees: +yaw the person's left, +pitch up.
  void look(Mode mode, double yawDegrees = 0.0, double pitchDegrees = 0.0);
  Mode mode() const { return mode_; }
  // Turns the eyes (FAPs 23-26) and the head (48-49) of `values` for time
  // `seconds` (any clock that only moves on); `cameraYaw`/`cameraPitch`
  // (degrees, as the orbit camera: +yaw the person's left, +pitch from above)
  // are looked at in Camera mode.
  void apply(FapValues& values, double seconds, double cameraYawDegrees, double cameraPitchDegrees);

private:
  Mode mode_ = Mode::Idle;
  double yaw_ = 0.0, pitch_ = 0.0;          // the target, degrees
  double eyeYaw_ = 0.0, eyePitch_ = 0.0;    // where the eyes are now
  double headYaw_ = 0.0, headPitch_ = 0.0;  // and the head
  double weight_ = 0.0;                     // 0 the idle gaze, 1 this
  double last_ = -1.0;
};

}  // namespace facestyler::live
