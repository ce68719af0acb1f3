// facestyler bench: the thesis's Tables 5-7 measured again (frame rate of the
// animated head by resolution and mode), plus bake times by map size and views.
#pragma once

#include "fap/synthetic_stream.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace facestyler::gpu {
class Context;
}
namespace facestyler {
struct GenericHead;
}

namespace facestyler::bench {

struct Resolution {
  uint32_t width, height;
};

struct FrameMode {
  bool textured = true;
  bool cached = true;     // false: "standard", every texture re-uploaded each frame
  bool fullScene = true;  // false: face only (no environment, no hair)
  std::string name() const;
};

struct FrameCell {
  Resolution resolution;
  FrameMode mode;
  size_t frames = 0;
  double medianMs = 0, p10Ms = 0, p90Ms = 0;  // frame time
  double cpuMs = 0;                           // animation CPU time per frame (median)
  double gpuMs = -1;                          // GPU time per frame (median; -1 without timestamps)
  double fps() const { return medianMs > 0 ? 1000.0 / medianMs : 0.0; }
};

struct BakeCell {
  uint32_t size = 0;
  int views = 0;
  double loadMs = 0, calibrateMs = 0, gpuBakeMs = 0, writeMs = 0, totalMs = 0;
};

struct Settings {
  const GenericHead* generic = nullptr;  // loaded once by the command
  std::filesystem::path head;            // baked head directory
  std::filesystem::path fap;             // empty: the built-in stream, the thesis's length
  std::filesystem::path environment;     // background for full-scene cells
  std::filesystem::path output;          // where CSV, JSON and PNG go
  size_t frames = kThesisStreamFrames;
  std::vector<Resolution> resolutions;
  std::vector<FrameMode> modes;
  std::vector<uint32_t> bakeSizes;
  std::vector<int> bakeViews;
  std::filesystem::path bakeProjectFdp;  // FDP file for the bake projects
};

std::vector<FrameCell> runFrameBench(gpu::Context& ctx, const Settings& s,
                                     const std::function<void(const FrameCell&)>& done);
std::vector<BakeCell> runBakeBench(gpu::Context& ctx, const Settings& s,
                                   const std::function<void(const BakeCell&)>& done);

nlohmann::json environmentInfo(gpu::Context& ctx);
void writeReports(const Settings& s, const nlohmann::json& environment, const std::vector<FrameCell>& frames,
                  const std::vector<BakeCell>& bakes);
std::string frameTable(const std::vector<FrameCell>& cells);
std::string bakeTable(const std::vector<BakeCell>& cells);

}  // namespace facestyler::bench
