#include "fap/synthetic_stream.h"

#include <cmath>
#include <numbers>

namespace facestyler {

FapStream syntheticTalkStream(size_t frames, double fps) {
  FapStream s;
  s.name = "facestyler-synthetic-talk";
  s.fps = fps;
  const double tau = 2.0 * std::numbers::pi;
  for (size_t i = 0; i < frames; ++i) {
    const double t = double(i) / fps;
    FapFrame f;
    f.number = static_cast<long long>(i);
    // Speech: a new viseme every 4 frames, blended with the previous one.
    f.mask[0] = true;
    const int phase = int(i / 4);
    f.viseme = {1 + (phase * 7) % 14, 1 + ((phase - 1) * 7 + 14 * 4) % 14, int(63.0 * double(i % 4) / 3.0), true};
    // An expression every 5 s, rising and fading.
    f.mask[1] = true;
    const int expression = 1 + int(t / 5.0) % 6;
    const double envelope = std::sin(std::fmod(t, 5.0) / 5.0 * std::numbers::pi);
    f.expression = {expression, int(63.0 * envelope), 0, 0, false, true};
    // Blinks every 3.2 s (6 frames), eyes wandering, head moving.
    const double blink = std::fmod(t, 3.2);
    const int lid = blink < 0.24 ? int(1024.0 * std::sin(blink / 0.24 * std::numbers::pi)) : 0;
    for (int n : {19, 20}) {
      f.mask[size_t(n - 1)] = true;
      f.value[size_t(n - 1)] = lid;
    }
    for (int n : {23, 24}) {
      f.mask[size_t(n - 1)] = true;
      f.value[size_t(n - 1)] = int(8000.0 * std::sin(tau * t / 4.0));
    }
    for (int n : {25, 26}) {
      f.mask[size_t(n - 1)] = true;
      f.value[size_t(n - 1)] = int(3000.0 * std::sin(tau * t / 5.5));
    }
    f.mask[47] = f.mask[48] = f.mask[49] = true;
    f.value[47] = int(4000.0 * std::sin(tau * t / 6.0));
    f.value[48] = int(9000.0 * std::sin(tau * t / 7.0));
    f.value[49] = int(2500.0 * std::sin(tau * t / 9.0));
    s.frames.push_back(f);
  }
  return s;
}

}  // namespace facestyler
