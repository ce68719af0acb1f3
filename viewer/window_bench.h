// The windowed frame rate (thesis Tables 5-7, measured where a person sees
// it): at each window size, the full scene presented through the swapchain,
// and the present-only ceiling of the display (a clear and a present, no
// scene), in the same run. `facestyler-viewer --bench 800x600,1280x720`.
#pragma once

#include "shell.h"

#include <functional>
#include <string>
#include <vector>

namespace facestyler::viewer {

struct WindowBenchRow {
  VkExtent2D size{};            // as the window got it
  double sceneFps = 0.0;        // the full scene, presented
  double presentOnlyFps = 0.0;  // clear + present
};

struct WindowBenchHooks {
  // Records the frame (scene or clear) into its acquired image, outside a pass at the end.
  std::function<void(ShellFrame&, bool scene)> record;
  std::function<void(uint32_t slot, size_t frame)> animate;  // the frame's FAP values
};

std::vector<WindowBenchRow> runWindowBench(WindowShell& shell, const std::vector<VkExtent2D>& sizes, long framesPerCell,
                                           const WindowBenchHooks& hooks);

// A JSON report of the rows (device and present mode named).
std::string windowBenchJson(const std::vector<WindowBenchRow>& rows, const std::string& device,
                            const std::string& presentMode, uint32_t images, long framesPerCell);

}  // namespace facestyler::viewer
