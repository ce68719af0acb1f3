#include "window_bench.h"

#include <chrono>
#include <cstdio>
#include <thread>

namespace facestyler::viewer {
namespace {

// Frames per second over `n` presented frames, after a few to settle.
double timeFrames(WindowShell& shell, long n, bool scene, const WindowBenchHooks& hooks) {
  constexpr long kSettle = 10;
  std::chrono::steady_clock::time_point start;
  for (long f = 0; f < n + kSettle;) {
    if (f == kSettle) {
      shell.presenter().frames().waitAll();
      start = std::chrono::steady_clock::now();
    }
    shell.window().poll();
    if (shell.frame([&](ShellFrame& frame) {
          hooks.animate(frame.slot, size_t(f));
          hooks.record(frame, scene);
        }))
      ++f;
  }
  shell.presenter().frames().waitAll();
  return double(n) / std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::vector<WindowBenchRow> runWindowBench(WindowShell& shell, const std::vector<VkExtent2D>& sizes, long framesPerCell,
                                           const WindowBenchHooks& hooks) {
  Window& window = shell.window();
  std::vector<WindowBenchRow> rows;
  for (const VkExtent2D& size : sizes) {
    window.requestSize(int(size.width), int(size.height));
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(3);
    while (std::chrono::steady_clock::now() < until) {
      window.poll();
      const VkExtent2D got = window.framebufferSize();
      if (got.width == size.width && got.height == size.height) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    shell.presenter().recreate();
    WindowBenchRow row;
    row.size = shell.swapchain().extent();
    row.presentOnlyFps = timeFrames(shell, framesPerCell, false, hooks);
    row.sceneFps = timeFrames(shell, framesPerCell, true, hooks);
    std::printf("window %ux%u: full scene %.1f fps, present-only %.1f fps (scene / ceiling %.2f)%s\n", row.size.width,
                row.size.height, row.sceneFps, row.presentOnlyFps, row.sceneFps / row.presentOnlyFps,
                row.size.width != size.width || row.size.height != size.height ? " (the display gave this size)" : "");
    std::fflush(stdout);
    rows.push_back(row);
  }
  return rows;
}

std::string windowBenchJson(const std::vector<WindowBenchRow>& rows, const std::string& device,
                            const std::string& presentMode, uint32_t images, long framesPerCell) {
  std::string s = "{\n  \"device\": \"" + device + "\",\n  \"present_mode\": \"" + presentMode +
                  "\",\n  \"swapchain_images\": " + std::to_string(images) +
                  ",\n  \"frames_per_cell\": " + std::to_string(framesPerCell) + ",\n  \"cells\": [";
  for (size_t i = 0; i < rows.size(); ++i) {
    char line[200];
    std::snprintf(line, sizeof line,
                  "%s\n    {\"width\": %u, \"height\": %u, \"window_fps\": %.2f, \"present_only_fps\": %.2f}",
                  i ? "," : "", rows[i].size.width, rows[i].size.height, rows[i].sceneFps, rows[i].presentOnlyFps);
    s += line;
  }
  return s + "\n  ]\n}\n";
}

}  // namespace facestyler::viewer
