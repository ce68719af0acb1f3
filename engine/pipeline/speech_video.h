// A FAP stream with its sound, rendered headless on the talking head and
// encoded as a video (media/video_writer.h): frame n of the stream is frame
// n of the video, at the stream's rate, and the sound starts with frame 0.
// The file appears only once complete (temporary file, then rename).
#pragma once

#include "fap/fap_file.h"
#include "media/video_writer.h"

#include <filesystem>
#include <functional>

namespace facestyler::gpu {
class Context;
}

namespace facestyler {

class TalkingHead;

struct SpeechVideoOptions {
  int width = 640, height = 480;  // even
  int crf = 20;
  std::function<void(double fraction)> progress;  // after each frame
};

struct SpeechVideoTimes {
  size_t frames = 0;
  double renderSeconds = 0.0;    // recording and submitting frames, waiting for the GPU (not for the encoder)
  double readbackSeconds = 0.0;  // copying frames out of mapped memory
  double encodeSeconds = 0.0;    // converting and encoding (a worker thread, overlapped)
  double totalSeconds = 0.0;     // wall time, start to renamed file
};

SpeechVideoTimes writeSpeechVideo(gpu::Context& ctx, TalkingHead& scene, const FapStream& stream, MonoAudio audio,
                                  const std::filesystem::path& output, const SpeechVideoOptions& options = {});

}  // namespace facestyler
