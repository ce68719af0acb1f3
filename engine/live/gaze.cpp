#include "live/gaze.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace facestyler::live {

namespace {

constexpr double kEyeYaw = 25.0, kEyePitch = 18.0;  // degrees the eyes turn before the head takes the rest
constexpr double kHeadShare = 0.35;                 // of any turn, the head's
constexpr double kEyeSeconds = 0.05, kHeadSeconds = 0.25, kBlendSeconds = 0.2;  // time constants
constexpr double kAngleUnit = 1e-5;                                             // an AU, radians

double approach(double now, double target, double dt, double tau) {
  return target + (now - target) * std::exp(-dt / tau);
}

float au(double degrees) { return float(degrees * std::numbers::pi / 180.0 / kAngleUnit); }

}  // namespace

void Gaze::look(Mode mode, double yawDegrees, double pitchDegrees) {
  mode_ = mode;
  yaw_ = std::clamp(yawDegrees, -90.0, 90.0);
  pitch_ = std::clamp(pitchDegrees, -60.0, 60.0);
}

void Gaze::apply(FapValues& v, double seconds, double cameraYawDegrees, double cameraPitchDegrees) {
  const double dt = last_ < 0.0 ? 0.0 : std::max(0.0, seconds - last_);
  last_ = seconds;
  double yaw = yaw_, pitch = pitch_;
  if (mode_ == Mode::Camera) {
    yaw = std::clamp(cameraYawDegrees, -90.0, 90.0);
    pitch = std::clamp(cameraPitchDegrees, -60.0, 60.0);
  }
  weight_ = approach(weight_, mode_ == Mode::Idle ? 0.0 : 1.0, dt, kBlendSeconds);
  if (mode_ != Mode::Idle) {
    // The head turns by a share of the angle and what is past the eyes' reach.
    const auto headPart = [](double angle, double reach) {
      const double past = std::max(0.0, std::abs(angle) - reach) * (angle < 0 ? -1.0 : 1.0);
      return kHeadShare * (angle - past) + past;
    };
    const double hy = headPart(yaw, kEyeYaw), hp = headPart(pitch, kEyePitch);
    headYaw_ = approach(headYaw_, hy, dt, kHeadSeconds);
    headPitch_ = approach(headPitch_, hp, dt, kHeadSeconds);
    eyeYaw_ = approach(eyeYaw_, std::clamp(yaw - headYaw_, -kEyeYaw, kEyeYaw), dt, kEyeSeconds);
    eyePitch_ = approach(eyePitch_, std::clamp(pitch - headPitch_, -kEyePitch, kEyePitch), dt, kEyeSeconds);
  }
  if (weight_ < 1e-4) return;
  const auto w = float(weight_);
  // FAP pitch turns the face down for a positive value; ours is up.
  const float eyeYaw = au(eyeYaw_), eyePitch = au(-eyePitch_);
  for (int f : {23, 24}) v[size_t(f - 1)] += (eyeYaw - v[size_t(f - 1)]) * w;
  for (int f : {25, 26}) v[size_t(f - 1)] += (eyePitch - v[size_t(f - 1)]) * w;
  v[48] += au(headYaw_) * w;     // head_yaw (49), over the idle sway
  v[47] += au(-headPitch_) * w;  // head_pitch (48)
}

}  // namespace facestyler::live
