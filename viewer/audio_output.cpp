#include "audio_output.h"

#include <SDL.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <mutex>

namespace facestyler::viewer {

struct AudioOutput::Shared {
  std::mutex mutex;  // guards samples and played against the audio thread
  std::vector<int16_t> samples;
  size_t played = 0;                 // samples handed to the device (the clip's, then silence)
  Clock::time_point lastCallback{};  // when the device last asked for more
};

AudioOutput::AudioOutput(int sampleRate) : rate_(sampleRate), shared_(std::make_unique<Shared>()) {
  if (SDL_InitSubSystem(SDL_INIT_AUDIO) != 0) {
    reason_ = std::string("no audio system (") + SDL_GetError() + ")";
    return;
  }
  SDL_AudioSpec want{}, have{};
  want.freq = sampleRate;
  want.format = AUDIO_S16SYS;
  want.channels = 1;
  want.samples = 512;  // ~23 ms at 22050 Hz: the clock's granularity before interpolation
  want.callback = &AudioOutput::callback;
  want.userdata = this;
  device_ = SDL_OpenAudioDevice(nullptr, 0, &want, &have, 0);
  if (device_ == 0) {
    reason_ = std::string("no audio device (") + SDL_GetError() + ")";
    SDL_QuitSubSystem(SDL_INIT_AUDIO);
    return;
  }
  bufferSamples_ = have.samples;
  SDL_PauseAudioDevice(device_, 0);
}

AudioOutput::~AudioOutput() {
  if (device_) {
    SDL_CloseAudioDevice(device_);
    SDL_QuitSubSystem(SDL_INIT_AUDIO);
  }
}

std::string AudioOutput::driver() const {
  const char* d = device_ ? SDL_GetCurrentAudioDriver() : nullptr;
  return d ? d : "none";
}

void AudioOutput::callback(void* user, uint8_t* stream, int bytes) {
  auto* self = static_cast<AudioOutput*>(user);
  Shared& s = *self->shared_;
  std::lock_guard lock(s.mutex);
  const size_t want = size_t(bytes) / sizeof(int16_t);
  const size_t n = std::min(want, s.samples.size() - std::min(s.played, s.samples.size()));
  if (n) std::memcpy(stream, s.samples.data() + s.played, n * sizeof(int16_t));
  std::memset(stream + n * sizeof(int16_t), 0, (want - n) * sizeof(int16_t));
  s.played += want;  // silence after the clip counts too: the clock runs on to its end
  s.lastCallback = Clock::now();
}

void AudioOutput::play(std::vector<int16_t> samples) {
  if (device_) SDL_LockAudioDevice(device_);
  {
    std::lock_guard lock(shared_->mutex);
    shared_->samples = std::move(samples);
    shared_->played = 0;
    shared_->lastCallback = Clock::now();
  }
  if (device_) SDL_UnlockAudioDevice(device_);
  silentStart_ = Clock::now();
}

size_t AudioOutput::append(const std::vector<int16_t>& samples) {
  if (device_) SDL_LockAudioDevice(device_);
  size_t gap = 0;
  {
    std::lock_guard lock(shared_->mutex);
    std::vector<int16_t>& clip = shared_->samples;
    // The silence heard since the clip ran out: handed to the device (played
    // counts it), or, with no device, the wall-clock time past its end.
    const size_t heard =
        device_ ? shared_->played : size_t(std::chrono::duration<double>(Clock::now() - silentStart_).count() * rate_);
    gap = heard > clip.size() ? heard - clip.size() : 0;
    clip.resize(clip.size() + gap, 0);
    clip.insert(clip.end(), samples.begin(), samples.end());
  }
  if (device_) SDL_UnlockAudioDevice(device_);
  return gap;
}

void AudioOutput::stop() {
  if (device_) SDL_LockAudioDevice(device_);
  {
    // What the device takes next fades out over 5 ms, and the clip ends there.
    std::lock_guard lock(shared_->mutex);
    std::vector<int16_t>& clip = shared_->samples;
    const size_t heard =
        device_ ? shared_->played : size_t(std::chrono::duration<double>(Clock::now() - silentStart_).count() * rate_);
    const size_t from = std::min(heard, clip.size());
    const size_t to = std::min(clip.size(), from + size_t(rate_ / 200));
    for (size_t i = from; i < to; ++i) clip[i] = int16_t(double(clip[i]) * double(to - i) / double(to - from + 1));
    clip.resize(to);
  }
  if (device_) SDL_UnlockAudioDevice(device_);
}

double AudioOutput::clipSeconds() const {
  std::lock_guard lock(shared_->mutex);
  return double(shared_->samples.size()) / rate_;
}

double AudioOutput::position() const {
  std::lock_guard lock(shared_->mutex);
  const double length = double(shared_->samples.size()) / rate_;
  if (!device_) return std::min(length, std::chrono::duration<double>(Clock::now() - silentStart_).count());
  // The device holds one buffer: the sample heard now is a buffer behind the
  // last one handed over, plus the time since that hand-over.
  const double handed = double(shared_->played) / rate_;
  const double since = std::chrono::duration<double>(Clock::now() - shared_->lastCallback).count();
  const double buffer = double(bufferSamples_) / rate_;
  return std::clamp(handed - buffer + std::min(since, buffer), 0.0, length);
}

}  // namespace facestyler::viewer
