// `facestyler bench --say`: a 10 s sentence to an MP4 (synthesis, render,
// readback, encode, total) at 640x480 and 1280x720, against the goal of 2x
// realtime; and the viewer's time to first audio (cold and warm starts, SDL's
// disk audio driver where there is no sound card). say.csv / say.json.
#pragma once

#include "bench/bench.h"

#include <filesystem>
#include <string>
#include <vector>

namespace facestyler::bench {

struct SayCell {
  Resolution resolution;
  double speechSeconds = 0;
  double synthesisS = 0, renderS = 0, readbackS = 0, encodeS = 0, totalS = 0;  // medians of the runs
  double realtime() const { return totalS > 0 ? speechSeconds / totalS : 0.0; }
};

struct FirstAudio {
  std::string driver;
  std::vector<double> firstAudioS;       // after process start, per run (the first cold)
  std::vector<double> afterFirstFrameS;  // after the first frame was presented
  std::vector<double> firstFrameS;
};

std::vector<SayCell> runSayBench(gpu::Context& ctx, const GenericHead& generic, const std::filesystem::path& head,
                                 const std::vector<Resolution>& sizes, int runs, const std::filesystem::path& output);
FirstAudio runFirstAudioBench(const std::filesystem::path& head, int runs, const std::filesystem::path& output);
void writeSayReports(const std::vector<SayCell>& cells, const FirstAudio& audio, const std::string& device,
                     const std::filesystem::path& output);
std::string sayTable(const std::vector<SayCell>& cells, const FirstAudio& audio);

}  // namespace facestyler::bench
