// `facestyler bench --window`: the windowed frame rate, measured by the viewer
// through its swapchain (`facestyler-viewer --bench`, under Xvfb when there is
// no display), beside the display's present-only ceiling and the headless rate
// of the same scene from this run: the thesis's Tables 5-7 where a person sees them.
#pragma once

#include "bench/bench.h"

#include <filesystem>
#include <string>
#include <vector>

namespace facestyler::bench {

struct WindowCell {
  Resolution resolution;
  double windowFps = 0, presentOnlyFps = 0, headlessFps = 0;
};

// Runs the viewer on `head` at `resolutions` (frames per cell), reads its JSON
// and joins the headless full-scene rate from `frames` (0 where none). Writes
// window.json and window.csv into `output`. Throws Error naming what failed.
std::vector<WindowCell> runWindowBench(const std::filesystem::path& head, const std::string& environment,
                                       const std::vector<Resolution>& resolutions, size_t frames,
                                       const std::vector<FrameCell>& headless, const std::filesystem::path& output);

std::string windowTable(const std::vector<WindowCell>& cells);

}  // namespace facestyler::bench
