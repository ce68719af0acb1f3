// facestyler init | bake | demo: photographs -> project -> baked head (the
// commands' side: progress, printing, the JSON summary).
#include "commands.h"
#include "core/program.h"
#include "gpu/context.h"
#include "pipeline/head_builder.h"
#include "progress.h"
#include "reconstruct.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <map>

namespace facestyler::cli {

namespace fs = std::filesystem;

void printInitReport(const InitReport& report) {
  for (const std::string& l : report.lines) std::printf("%s\n", l.c_str());
  for (const std::string& w : report.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
}

nlohmann::json bakeProject(gpu::Context& ctx, const GenericHead& generic, BakeRequest request, ProgressBar* shared,
                           double from) {
  ProgressBar own;
  ProgressBar& bar = shared ? *shared : own;
  request.options.note = [&](const std::string& note) {
    bar.finish();  // the note on a line of its own; the bar is drawn again below it
    // Waiting on another bake is said while it waits; the rest after the bake succeeds.
    if (note.starts_with("waiting for another writer")) program().noteNow(note);
    else
      printNote(note);
  };
  request.options.progress = [&bar, from](const std::string& stage, double f) {
    static const std::map<std::string, std::pair<double, double>> span = {{"load", {0.0, 0.15}},
                                                                          {"calibrate", {0.15, 0.25}},
                                                                          {"bake", {0.25, 0.85}},
                                                                          {"preview", {0.85, 0.97}},
                                                                          {"done", {1.0, 1.0}}};
    const auto it = span.find(stage);
    const auto [a, z] = it == span.end() ? std::pair{0.0, 1.0} : it->second;
    bar.update(stage, from + (1.0 - from) * (a + (z - a) * f));
  };
  const BakedHead baked = bakeHead(ctx, generic, request);
  const HeadBuild& build = baked.build;
  const std::vector<fs::path>& files = baked.written;
  bar.finish();

  nlohmann::json j;
  j["project"] = request.project.string();
  j["output"] = request.output.value_or(fs::path()).string();
  j["device"] = ctx.device().info().properties.deviceName;
  j["views"] = baked.views;
  j["face_map"] = {{"size", request.options.faceMapSize}};
  size_t seen = 0;
  for (size_t i = 3; i < build.assets.faceMap.pixels.size(); i += 4) seen += build.assets.faceMap.pixels[i] == 255;
  j["face_map"]["seen_fraction"] = double(seen) / (double(build.assets.faceMap.pixels.size()) / 4.0);
  j["hair"] = {
      {"points", kHairPointCount},
      {"triangles", build.shape.hairVrml.mesh.triangleCount()},
      {"shell_triangles", build.assets.hair ? build.assets.hair->triangleCount() : 0},
      {"style", build.shape.hairStyle.hair ? std::string(toString(build.shape.hairStyle.length)) : "none (bald)"},
      {"evidence", build.shape.hairStyle.evidence}};
  j["lighting"] = nlohmann::json::array();
  for (const ViewLighting& v : build.maps.lighting.views)
    j["lighting"].push_back({{"view", v.view}, {"delit", v.delit}, {"samples", v.samples}, {"residual", v.residual}});
  j["iris_visible_fraction"] = build.maps.irisVisible;
  j["triangles"] = build.shape.head.skin.triangleCount();
  j["timings_ms"] = {{"load", baked.timings.loadMs},          {"calibrate", baked.timings.calibrateMs},
                     {"gpu_bake", baked.timings.gpuBakeMs},   {"gpu_bake_device", baked.timings.gpuBakeDeviceMs},
                     {"light_fit", baked.timings.lightFitMs}, {"completion", baked.timings.completionMs},
                     {"write", baked.timings.writeMs},        {"total", baked.timings.totalMs}};
  j["files"] = nlohmann::json::array();
  for (const fs::path& f : files) j["files"].push_back(f.filename().string());
  return j;
}

nlohmann::json makeHead(gpu::Context& ctx, const GenericHead& generic, const fs::path& root, InitRequest init,
                        BakeRequest bake, bool report) {
  if (init.output.empty()) init.output = root / "project" / (init.front.stem().string() + ".fsp");
  ProgressBar bar;
  bar.update("find the face", 0.0);
  const InitReport found = initProject(generic, init);
  bar.finish();
  if (report) printInitReport(found);
  bake.project = init.output;
  bake.output = root / "head";
  return bakeProject(ctx, generic, bake, &bar, 0.2);
}

nlohmann::json buildDemoHead(gpu::Context& ctx, const GenericHead& generic, const fs::path& root, const fs::path& photo,
                             bool report) {
  InitRequest init;
  init.front = photo;
  init.output = root / "project" / "demo.fsp";
  return makeHead(ctx, generic, root, init, BakeRequest{}, report);
}

}  // namespace facestyler::cli
