#include "speech/speech_animation.h"

#include "core/error.h"
#include "fap/high_level.h"
#include "speech/phoneme_visemes.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace facestyler {

int visemeAt(const std::vector<VisemeKey>& track, double seconds) {
  int viseme = 0;
  for (const VisemeKey& k : track) {
    if (k.seconds > seconds) break;
    viseme = k.viseme;
  }
  return viseme;
}

std::vector<SoundPause> soundPauses(const Speech& speech) {
  const int rate = speech.sampleRate > 0 ? speech.sampleRate : 22050;
  const size_t window = size_t(std::max(1, rate / 100));  // 10 ms
  const std::vector<int16_t>& x = speech.samples;
  std::vector<double> rms;
  for (size_t at = 0; at + window <= x.size(); at += window) {
    double sum = 0.0;
    for (size_t i = at; i < at + window; ++i) sum += double(x[i]) * double(x[i]);
    rms.push_back(std::sqrt(sum / double(window)));
  }
  if (rms.size() < 2) return {};
  std::vector<double> sorted = rms;
  const auto p95 = sorted.begin() + std::ptrdiff_t(0.95 * double(sorted.size() - 1));
  std::nth_element(sorted.begin(), p95, sorted.end());
  const double threshold = kPauseLevel * *p95, quiet = kQuietLevel * *p95;
  if (!(threshold > 0.0)) return {};  // a silent recording: nothing to tell pauses from
  const double step = double(window) / rate;
  std::vector<SoundPause> out;
  for (size_t i = 0; i < rms.size();) {
    if (rms[i] >= threshold) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j < rms.size() && rms[j] < threshold) ++j;
    const bool leading = i == 0, trailing = j == rms.size();
    if (leading && trailing) return {};  // no sound at all
    if (leading || trailing || double(j - i) * step >= kShortestPause) {
      // Its edges where the sound is really gone (kQuietLevel): a quiet
      // consonant at either end (an f, a th) is sound the lips make.
      size_t a = i, b = j;
      while (a < b && rms[a] >= quiet) ++a;
      while (b > a && rms[b - 1] >= quiet) --b;
      if (a == b) a = i, b = j;  // never that quiet (a noisy room): the run as it is
      out.push_back(
          {leading ? 0.0 : double(a) * step, trailing ? speech.seconds() : double(b) * step, leading, trailing});
    }
    i = j;
  }
  return out;
}

namespace {

// The mouth at rest through each pause of the sound: from where the sound
// stops (not holding its last shape) to just before it comes back, where the
// shape the sound resumes with starts (if the phonemes put it early in the
// pause, as a match that held a word's first phoneme through the silence
// does; a key within kAnticipation of the return is that sound's own and
// stays). Shorter gaps between words keep their co-articulation.
void restThroughPauses(std::vector<VisemeKey>& keys, const std::vector<SoundPause>& pauses) {
  for (const SoundPause& pause : pauses) {
    const double from = pause.leading ? 0.0 : pause.start;
    const double to = pause.trailing ? std::numeric_limits<double>::infinity() : pause.end - kOnsetLead;
    if (!(to > from)) continue;
    // Keys this close to the sound's return are its own onsets: they stay.
    const double kept = pause.trailing ? to : std::max(from, pause.end - kAnticipation);
    std::vector<VisemeKey> out;
    int resume = 0;
    bool onsetInPause = false;
    for (const VisemeKey& k : keys) {
      if (k.seconds < from) out.push_back(k);
      else if (k.seconds < kept)
        resume = k.viseme;  // the last shape placed early in the pause
      else if (k.seconds <= to)
        onsetInPause = true;
    }
    out.push_back({from, 0});
    if (resume != 0 && !onsetInPause) out.push_back({to, resume});
    for (const VisemeKey& k : keys)
      if (k.seconds >= kept) out.push_back(k);
    keys.clear();
    for (const VisemeKey& k : out) {  // one key per change; none for the rest the face starts in
      if (keys.empty() ? k.viseme == 0 : keys.back().viseme == k.viseme) continue;
      keys.push_back(k);
    }
  }
}

}  // namespace

std::vector<VisemeKey> visemeTrack(const Speech& speech) {
  const double rate = speech.sampleRate > 0 ? double(speech.sampleRate) : 22050.0;
  std::vector<VisemeKey> keys;
  const auto& ph = speech.phonemes;
  for (size_t i = 0; i < ph.size(); ++i) {
    int v = visemeForPhoneme(ph[i].ipa);
    for (size_t j = i + 1; v < 0; ++j) v = j < ph.size() ? visemeForPhoneme(ph[j].ipa) : 0;
    const double t = double(ph[i].sample) / rate;
    if (!keys.empty() && keys.back().viseme == v) continue;
    if (!keys.empty() && t <= keys.back().seconds) {  // two changes at one instant: the later shape wins
      keys.back().viseme = v;
      if (keys.size() >= 2 && keys[keys.size() - 2].viseme == v) keys.pop_back();
      continue;
    }
    if (keys.empty() && v == 0) continue;  // leading silence: the face starts neutral anyway
    keys.push_back({t, v});
  }
  if (!keys.empty() && keys.back().viseme != 0) keys.push_back({std::max(keys.back().seconds, speech.seconds()), 0});
  restThroughPauses(keys, soundPauses(speech));
  return keys;
}

Emotion parseEmotion(std::string_view text) {
  const size_t colon = text.find(':');
  const std::string_view name = text.substr(0, colon);
  Emotion e;
  for (int x = 1; x <= 6; ++x)
    if (name == expressionName(x)) e.expression = x;
  if (!e.expression) {
    std::string names;
    for (int x = 1; x <= 6; ++x) names += std::string(x > 1 ? ", " : "") + std::string(expressionName(x));
    throw Error(ErrorKind::InvalidInput, "unknown emotion '" + std::string(name) + "' (one of " + names + ")");
  }
  e.intensity = 0.7;
  if (colon != std::string_view::npos) {
    const std::string_view number = text.substr(colon + 1);
    double value = -1.0;
    const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
    if (ec != std::errc() || end != number.data() + number.size() || !(value >= 0.0 && value <= 1.0))
      throw Error(ErrorKind::InvalidInput, "emotion intensity '" + std::string(number) + "' is not a number in 0..1");
    e.intensity = value;
  }
  return e;
}

namespace {

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// The viseme part of the frame at time t.
Viseme visemeAt(const std::vector<VisemeKey>& keys, const std::vector<double>& half, double t) {
  // A frame shows the shape whose key is nearest to it, not the last one before
  // it: keys are taken half a frame early (the lips lead the sound, as people's do).
  size_t i = keys.size();
  while (i > 0 && keys[i - 1].seconds - half[i - 1] > t) --i;
  if (i == 0) return {0, 0, 63, true};
  const size_t k = i - 1;
  const int previous = k > 0 ? keys[k - 1].viseme : 0;
  if (half[k] > 0.0 && t < keys[k].seconds + half[k]) {
    const double w = smoothstep((t - (keys[k].seconds - half[k])) / (2.0 * half[k]));
    return {keys[k].viseme, previous, int(std::lround(63.0 * w)), true};
  }
  return {keys[k].viseme, keys[k].viseme, 63, true};
}

}  // namespace

FapStream speechFapStream(const std::vector<VisemeKey>& keys, double seconds, const SpeechAnimationOptions& options) {
  if (!(options.fps > 0.0 && options.fps <= 1000.0))
    throw Error(ErrorKind::InvalidInput, "frame rate " + std::to_string(options.fps) + " is outside (0, 1000]");
  constexpr double kHalfBlend = 0.040;  // each change of shape blends over up to 80 ms
  std::vector<double> half(keys.size());
  for (size_t i = 0; i < keys.size(); ++i) {
    const double before = i > 0 ? keys[i].seconds - keys[i - 1].seconds : std::numeric_limits<double>::infinity();
    const double after =
        i + 1 < keys.size() ? keys[i + 1].seconds - keys[i].seconds : std::numeric_limits<double>::infinity();
    half[i] = std::min({kHalfBlend, 0.5 * before, 0.5 * after});
  }
  FapStream s;
  s.name = "facestyler-speech";
  s.fps = options.fps;
  const auto frames = size_t(std::max(1.0, std::ceil(seconds * options.fps)) + 1);  // the last shows the face at rest
  std::mt19937_64 random(options.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  double nextBlink = 0.8 + 1.5 * uniform(random);
  constexpr double kBlinkSeconds = 0.2;
  const double tau = 2.0 * std::numbers::pi;
  double phase[6];
  for (double& p : phase) p = tau * uniform(random);
  const Emotion& emotion = options.emotion;
  for (size_t n = 0; n < frames; ++n) {
    const double t = double(n) / options.fps;
    FapFrame f;
    f.number = static_cast<long long>(n);
    f.mask[0] = true;
    f.viseme = visemeAt(keys, half, t + 0.5 / options.fps);
    if (emotion.expression) {
      f.mask[1] = true;
      const double envelope = smoothstep(t / 0.6) * smoothstep((seconds + 0.3 - t) / 0.6);
      f.expression = {emotion.expression, int(std::lround(63.0 * emotion.intensity * envelope)), 0, 0, false, true};
    }
    if (options.blinks) {
      while (t > nextBlink + kBlinkSeconds) nextBlink += 2.0 + 3.5 * uniform(random);
      const double u = (t - nextBlink) / kBlinkSeconds;
      const int lid = u >= 0.0 && u <= 1.0 ? int(std::lround(1024.0 * std::sin(u * std::numbers::pi))) : 0;
      for (int fap : {19, 20}) {
        f.mask[size_t(fap - 1)] = true;
        f.value[size_t(fap - 1)] = lid;
      }
    }
    if (options.headMotion) {  // a slow sway: two incommensurate periods per axis, a few degrees at most
      const auto sway = [&](int axis, double amplitude, double period) {
        return int(std::lround(amplitude * (0.7 * std::sin(tau * t / period + phase[2 * axis]) +
                                            0.3 * std::sin(tau * t / (period * 0.37) + phase[2 * axis + 1]))));
      };
      f.mask[47] = f.mask[48] = f.mask[49] = true;
      f.value[47] = sway(0, 2500.0, 5.3);  // pitch, 1e-5 rad
      f.value[48] = sway(1, 4500.0, 7.1);  // yaw
      f.value[49] = sway(2, 1500.0, 9.7);  // roll
    }
    s.frames.push_back(f);
  }
  return s;
}

int dominantViseme(const FapFrame& frame) {
  if (!frame.mask[0]) return 0;
  return frame.viseme.blend >= 32 ? frame.viseme.select1 : frame.viseme.select2;
}

}  // namespace facestyler
