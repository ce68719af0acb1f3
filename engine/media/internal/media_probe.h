// Reading media files back with FFmpeg's libraries: what a player would see
// (the streams, every video frame's presentation time, the decoded sound).
// Tests use it to check what `facestyler say` wrote.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace facestyler {

struct ProbedMedia {
  std::string videoCodec, audioCodec;  // FFmpeg's names; empty if absent
  int width = 0, height = 0;
  std::vector<double> videoFrameSeconds;  // presentation times, in order
  std::vector<double> videoFrameLuma;     // each decoded frame's mean luma (0..255), in presentation order
  int sampleRate = 0;
  std::vector<float> audio;        // decoded, mono (channels averaged), from presentation time 0
  double audioStartSeconds = 0.0;  // presentation time of the first decoded sample
};

// Throws facestyler::Error naming the file if it cannot be read or decoded.
ProbedMedia probeMedia(const std::filesystem::path& path);

}  // namespace facestyler
