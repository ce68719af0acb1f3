// Video files with FFmpeg's libraries: H.264 (libx264) and AAC in MP4 (or
// MOV/MKV by extension), frames encoded on a worker thread while the caller
// renders the next ones. Audio is given whole up front and interleaved with
// the video as frames arrive; or, live, it comes with each frame, and the
// file (or a pipe: "-") is fragmented MP4, readable as it is written, or raw
// frames and PCM in NUT for a media server. The writer writes `path`
// directly: callers that must not leave a half-written file wrap it in
// writeAtomically.
#pragma once

#include "image/image.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace facestyler {

struct VideoSettings {
  int width = 640, height = 480;  // even
  int fps = 25;
  int crf = 20;  // x264 quality: 0 lossless .. 51 worst
  const char* preset = "veryfast";
  // Live: the sound comes with each frame (addFrame's second argument) at
  // `liveSampleRate`, the encoder waits for no frames ahead (x264's
  // zerolatency), a key frame each second.
  bool live = false;
  int liveSampleRate = 22050;
  // "" the container the name picks; "fmp4" fragmented MP4 (a fragment each
  // key frame, no index to seek back for: a pipe can carry it); "nut" raw
  // frames (YUV 4:2:0) and 16-bit PCM in FFmpeg's NUT container.
  std::string container;
};

struct MonoAudio {
  std::vector<int16_t> samples;
  int sampleRate = 22050;
};

struct VideoTimes {
  double encodeSeconds = 0.0;  // worker time spent converting and encoding
  double waitSeconds = 0.0;    // caller time spent waiting for a free queue slot
};

// Throws Error(InvalidInput) naming `path` unless its name picks a container
// FFmpeg writes (.mp4, .mov, .mkv, ...): before any frame is rendered, and
// naming the user's file, not the temporary one the video is written to.
void checkVideoName(const std::filesystem::path& path);

class VideoWriter {
public:
  // Throws facestyler::Error naming `path` if it cannot be opened or the
  // encoders are missing.
  VideoWriter(const std::filesystem::path& path, const VideoSettings& settings, MonoAudio audio);
  ~VideoWriter();  // abandons an unfinished file (the caller removes it)
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Queues frame n (RGBA, the settings' size) and, live, the sound heard
  // with it; blocks while 3 frames wait.
  void addFrame(Image8 frame, std::vector<int16_t> sound = {});
  // Encodes the rest of the audio, flushes both encoders, writes the index.
  // Rethrows the first encoding error.
  void finish();
  VideoTimes times() const;

private:
  struct State;
  std::unique_ptr<State> state_;
};

// A WAV file (16-bit PCM, mono), written atomically.
void writeWav(const std::filesystem::path& path, const MonoAudio& audio);

}  // namespace facestyler
