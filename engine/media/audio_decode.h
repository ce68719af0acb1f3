// A recording read with FFmpeg's libraries (WAV, MP3, Ogg, FLAC, the sound of
// an MP4, ...): its best audio stream, decoded, mixed to mono and resampled.
#pragma once

#include "media/video_writer.h"

#include <filesystem>

namespace facestyler {

// Throws Error naming the file: Io if it cannot be opened, Format if it holds
// no audio or does not decode, Limit past `maxSeconds` (default two hours).
MonoAudio decodeAudioFile(const std::filesystem::path& path, int sampleRate, double maxSeconds = 7200.0);

// The same sound at another rate (libswresample).
MonoAudio resampled(const MonoAudio& audio, int sampleRate);

}  // namespace facestyler
