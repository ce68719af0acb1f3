#include "bench/window_run.h"

#include "bench/spawn.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "project/text_reader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace facestyler::bench {
namespace {

double headlessFor(const std::vector<FrameCell>& headless, const Resolution& r) {
  for (const FrameCell& c : headless)
    if (c.resolution.width == r.width && c.resolution.height == r.height && c.mode.textured && c.mode.cached &&
        c.mode.fullScene)
      return c.fps();
  return 0.0;
}

}  // namespace

std::vector<WindowCell> runWindowBench(const std::filesystem::path& head, const std::string& environment,
                                       const std::vector<Resolution>& resolutions, size_t frames,
                                       const std::vector<FrameCell>& headless, const std::filesystem::path& output) {
  std::string sizes;
  for (const Resolution& r : resolutions)
    sizes += (sizes.empty() ? "" : ",") + std::to_string(r.width) + "x" + std::to_string(r.height);
  std::filesystem::create_directories(output);
  const std::filesystem::path viewerJson = output / "window_viewer.json";
  std::vector<std::string> args;
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) args = {"xvfb-run", "-a", "-s", "-screen 0 1920x1200x24"};  // no display: a virtual one
  args.insert(args.end(), {viewerPath("bench --window").string(), "--head", head.string(), "--environment", environment,
                           "--bench", sizes, "--bench-frames", std::to_string(std::clamp<size_t>(frames, 10, 100000)),
                           "--bench-json", viewerJson.string()});
  std::fflush(stdout);
  if (const int rc = runProgram(args, "bench --window"); rc != 0)
    throw Error(ErrorKind::Io, "bench --window: " + args[0] + " exited with " + std::to_string(rc) +
                                   (display && *display ? "" : " (is xvfb-run installed?)"));
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(readTextFile(viewerJson.string()));
  } catch (const nlohmann::json::exception& e) {
    throwFileError(ErrorKind::Format, viewerJson.string(), std::string("not the viewer's bench JSON: ") + e.what());
  }
  std::vector<WindowCell> cells;
  for (const auto& c : j.at("cells")) {
    WindowCell w;
    w.resolution = {c.at("width").get<uint32_t>(), c.at("height").get<uint32_t>()};
    w.windowFps = c.at("window_fps").get<double>();
    w.presentOnlyFps = c.at("present_only_fps").get<double>();
    w.headlessFps = headlessFor(headless, w.resolution);
    cells.push_back(w);
  }
  std::string csv = "width,height,window_fps,present_only_fps,headless_fps,window_over_ceiling,window_over_lower\n";
  nlohmann::json out = {{"device", j.value("device", "")},
                        {"present_mode", j.value("present_mode", "")},
                        {"swapchain_images", j.value("swapchain_images", 0)},
                        {"frames_per_cell", j.value("frames_per_cell", 0)},
                        {"cells", nlohmann::json::array()}};
  for (const WindowCell& w : cells) {
    const double lower = w.headlessFps > 0 ? std::min(w.presentOnlyFps, w.headlessFps) : w.presentOnlyFps;
    char line[256];
    std::snprintf(line, sizeof line, "%u,%u,%.2f,%.2f,%.2f,%.3f,%.3f\n", w.resolution.width, w.resolution.height,
                  w.windowFps, w.presentOnlyFps, w.headlessFps,
                  w.presentOnlyFps > 0 ? w.windowFps / w.presentOnlyFps : 0.0, lower > 0 ? w.windowFps / lower : 0.0);
    csv += line;
    out["cells"].push_back({{"width", w.resolution.width},
                            {"height", w.resolution.height},
                            {"window_fps", w.windowFps},
                            {"present_only_fps", w.presentOnlyFps},
                            {"headless_fps", w.headlessFps}});
  }
  writeFileAtomically(output / "window.csv", csv);
  writeFileAtomically(output / "window.json", out.dump(2) + "\n");
  std::filesystem::remove(viewerJson);
  return cells;
}

std::string windowTable(const std::vector<WindowCell>& cells) {
  std::string t = "size        window fps  present-only  headless  window/ceiling  window/lower\n";
  for (const WindowCell& w : cells) {
    const double lower = w.headlessFps > 0 ? std::min(w.presentOnlyFps, w.headlessFps) : w.presentOnlyFps;
    char line[160];
    std::snprintf(line, sizeof line, "%-10s %11.1f %13.1f %9.1f %15.2f %13.2f\n",
                  (std::to_string(w.resolution.width) + "x" + std::to_string(w.resolution.height)).c_str(), w.windowFps,
                  w.presentOnlyFps, w.headlessFps, w.presentOnlyFps > 0 ? w.windowFps / w.presentOnlyFps : 0.0,
                  lower > 0 ? w.windowFps / lower : 0.0);
    t += line;
  }
  return t;
}

}  // namespace facestyler::bench
