#include "bench.h"
#include "core/atomic_file.h"
#include "gpu/context.h"
#include "image/image_io.h"
#include "image/tiny_text.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <thread>

namespace facestyler::bench {
namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void drawText(Image8& img, int x, int y, const std::string& text, int scale, std::array<uint8_t, 3> color) {
  drawTinyText(img, x, y, text, scale, color);
}

void fillRect(Image8& img, int x0, int y0, int x1, int y1, std::array<uint8_t, 3> c) {
  for (int y = std::max(y0, 0); y < std::min(y1, img.height); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, img.width); ++x) std::copy_n(c.data(), 3, img.at(x, y));
}

const std::array<std::array<uint8_t, 3>, 8> kColors = {{{66, 133, 244}, {219, 68, 55}, {244, 180, 0}, {15, 157, 88},
                                                       {171, 71, 188}, {0, 172, 193}, {255, 112, 67}, {120, 144, 156}}};

Image8 chart(const std::vector<FrameCell>& frames, const std::vector<BakeCell>& bakes) {
  Image8 img(1200, 800, 255);
  for (size_t i = 0; i < img.pixels.size(); i += 4) img.pixels[i] = img.pixels[i + 1] = img.pixels[i + 2] = 250;
  // Top: fps by resolution (groups) and mode (colours, in the order of the table).
  std::vector<std::string> modes;
  for (const FrameCell& c : frames)
    if (std::find(modes.begin(), modes.end(), c.mode.name()) == modes.end()) modes.push_back(c.mode.name());
  std::vector<std::pair<uint32_t, uint32_t>> res;
  for (const FrameCell& c : frames)
    if (std::find(res.begin(), res.end(), std::pair{c.resolution.width, c.resolution.height}) == res.end())
      res.push_back({c.resolution.width, c.resolution.height});
  double maxFps = 1.0;
  for (const FrameCell& c : frames) maxFps = std::max(maxFps, c.fps());
  const int top = 40, height = 300, left = 60, groupWidth = res.empty() ? 1 : (1100 / int(res.size()));
  fillRect(img, left, top + height, 1160, top + height + 2, {0, 0, 0});
  for (size_t g = 0; g < res.size(); ++g) {
    const int gx = left + int(g) * groupWidth;
    drawText(img, gx + 10, top + height + 12, std::to_string(res[g].first) + "x" + std::to_string(res[g].second), 3, {0, 0, 0});
    const int barWidth = std::max(4, (groupWidth - 30) / std::max<int>(1, int(modes.size())));
    for (const FrameCell& c : frames) {
      if (c.resolution.width != res[g].first || c.resolution.height != res[g].second) continue;
      const size_t m = size_t(std::find(modes.begin(), modes.end(), c.mode.name()) - modes.begin());
      const int h = int(double(height) * c.fps() / maxFps);
      const int x = gx + 10 + int(m) * barWidth;
      fillRect(img, x, top + height - h, x + barWidth - 2, top + height, kColors[m % kColors.size()]);
      drawText(img, x, top + height - h - 12, fmt("%.0f", c.fps()), 2, {0, 0, 0});
    }
  }
  // Legend: a swatch per mode in table order.
  for (size_t m = 0; m < modes.size(); ++m) fillRect(img, 60 + int(m) * 40, 10, 90 + int(m) * 40, 24, kColors[m % kColors.size()]);
  // Bottom: bake time (ms) by size and views, stacked load / calibrate / GPU bake / write.
  const int btop = 440, bheight = 300;
  double maxMs = 1.0;
  for (const BakeCell& c : bakes) maxMs = std::max(maxMs, c.totalMs);
  fillRect(img, left, btop + bheight, 1160, btop + bheight + 2, {0, 0, 0});
  const int bw = bakes.empty() ? 1 : std::min(100, 1080 / int(bakes.size()));
  for (size_t i = 0; i < bakes.size(); ++i) {
    const BakeCell& c = bakes[i];
    const int x = left + 10 + int(i) * bw;
    double acc = 0.0;
    const double parts[] = {c.loadMs, c.calibrateMs, c.gpuBakeMs, c.writeMs};
    for (int k = 0; k < 4; ++k) {
      const int y0 = btop + bheight - int(double(bheight) * (acc + parts[k]) / maxMs);
      const int y1 = btop + bheight - int(double(bheight) * acc / maxMs);
      fillRect(img, x, y0, x + bw - 8, y1, kColors[size_t(4 + k) % kColors.size()]);
      acc += parts[k];
    }
    drawText(img, x, btop + bheight - int(double(bheight) * acc / maxMs) - 12, fmt("%.0f", c.totalMs), 2, {0, 0, 0});
    drawText(img, x, btop + bheight + 10, std::to_string(c.size), 2, {0, 0, 0});
    drawText(img, x, btop + bheight + 24, std::to_string(c.views) + "x", 2, {0, 0, 0});
  }
  return img;
}

}  // namespace

nlohmann::json environmentInfo(gpu::Context& ctx) {
  const auto& d = ctx.device().info();
  const char* lp = std::getenv("LP_NUM_THREADS");
  nlohmann::json j;
  j["device"] = d.properties.deviceName;
  j["device_type"] = gpu::deviceTypeName(d.properties.deviceType);
  j["driver"] = std::string(d.driver.driverName) + " " + d.driver.driverInfo;
  j["vulkan"] = std::to_string(VK_API_VERSION_MAJOR(d.properties.apiVersion)) + "." +
                std::to_string(VK_API_VERSION_MINOR(d.properties.apiVersion)) + "." +
                std::to_string(VK_API_VERSION_PATCH(d.properties.apiVersion));
  j["lp_num_threads"] = lp ? std::string(lp) : std::string("default");
  j["cpu_count"] = std::thread::hardware_concurrency();
  return j;
}

std::string frameTable(const std::vector<FrameCell>& cells) {
  std::ostringstream os;
  os << "resolution  mode                       frames  median ms  p10 ms  p90 ms     fps  CPU ms  GPU ms\n";
  for (const FrameCell& c : cells) {
    char line[200];
    std::snprintf(line, sizeof line, "%4ux%-6u  %-25s %6zu  %9.2f  %6.2f  %6.2f  %6.1f  %6.3f  %6.2f\n", c.resolution.width,
                  c.resolution.height, c.mode.name().c_str(), c.frames, c.medianMs, c.p10Ms, c.p90Ms, c.fps(), c.cpuMs,
                  c.gpuMs);
    os << line;
  }
  return os.str();
}

std::string bakeTable(const std::vector<BakeCell>& cells) {
  std::ostringstream os;
  os << "map size  views   load ms  calibrate ms  GPU bake ms  write ms  total ms\n";
  for (const BakeCell& c : cells) {
    char line[160];
    std::snprintf(line, sizeof line, "%8u  %5d  %8.1f  %12.1f  %11.1f  %8.1f  %8.1f\n", c.size, c.views, c.loadMs,
                  c.calibrateMs, c.gpuBakeMs, c.writeMs, c.totalMs);
    os << line;
  }
  return os.str();
}

void writeReports(const Settings& s, const nlohmann::json& environment, const std::vector<FrameCell>& frames,
                  const std::vector<BakeCell>& bakes) {
  std::ostringstream csv;
  csv << "kind,width,height,mode,frames,median_ms,p10_ms,p90_ms,fps,cpu_ms,gpu_ms,map_size,views,load_ms,calibrate_ms,"
         "gpu_bake_ms,write_ms,total_ms\n";
  nlohmann::json j;
  j["environment"] = environment;
  j["frames"] = nlohmann::json::array();
  for (const FrameCell& c : frames) {
    csv << "frame," << c.resolution.width << ',' << c.resolution.height << ',' << c.mode.name() << ',' << c.frames << ','
        << c.medianMs << ',' << c.p10Ms << ',' << c.p90Ms << ',' << c.fps() << ',' << c.cpuMs << ',' << c.gpuMs
        << ",,,,,,,\n";
    j["frames"].push_back({{"width", c.resolution.width}, {"height", c.resolution.height}, {"mode", c.mode.name()},
                           {"textured", c.mode.textured}, {"cached", c.mode.cached}, {"full_scene", c.mode.fullScene},
                           {"frames", c.frames}, {"median_ms", c.medianMs}, {"p10_ms", c.p10Ms}, {"p90_ms", c.p90Ms},
                           {"fps", c.fps()}, {"cpu_ms", c.cpuMs}, {"gpu_ms", c.gpuMs}});
  }
  j["bake"] = nlohmann::json::array();
  for (const BakeCell& c : bakes) {
    csv << "bake,,,,,,,,,,," << c.size << ',' << c.views << ',' << c.loadMs << ',' << c.calibrateMs << ',' << c.gpuBakeMs
        << ',' << c.writeMs << ',' << c.totalMs << '\n';
    j["bake"].push_back({{"map_size", c.size}, {"views", c.views}, {"load_ms", c.loadMs}, {"calibrate_ms", c.calibrateMs},
                         {"gpu_bake_ms", c.gpuBakeMs}, {"write_ms", c.writeMs}, {"total_ms", c.totalMs}});
  }
  std::filesystem::create_directories(s.output);
  writeFileAtomically(s.output / "bench.csv", csv.str());
  writeFileAtomically(s.output / "bench.json", j.dump(2) + "\n");
  saveImage(s.output / "bench.png", chart(frames, bakes));
}

}  // namespace facestyler::bench
