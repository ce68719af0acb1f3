// facestyler bench-bake: GPU bake time of the face map from N synthetic views,
// repeated, median reported (the engine's part of the bake benchmark).
#include "bake/baker.h"
#include "commands.h"
#include "core/statistics.h"
#include "gpu/context.h"
#include "gpu/upload.h"
#include "head/generic_head.h"
#include "mesh/mesh_ops.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <random>

namespace facestyler::cli {

namespace {

struct BakeBenchArgs {
  uint32_t size = 2048;
  int views = 3;
  int width = 1612, height = 1368;
  int repeats = 7;
};

Image8 noisePhoto(int w, int h, unsigned seed) {
  Image8 img(w, h);
  std::mt19937 rng(seed);
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = (i % 4 == 3) ? 255 : uint8_t(rng() >> 24);
  return img;
}

int runBakeBench(const GlobalOptions& global, const BakeBenchArgs& a) {
  gpu::Context ctx(contextOptions(global));
  const GenericHead head = makeHumanHead();
  const CylinderProjection cylinder = CylinderProjection::fit(head.skin);
  const Bounds b = boundsOf(head.skin);
  std::vector<gpu::GpuImage> photos;
  std::vector<BakeView> views;
  photos.reserve(size_t(a.views));
  for (int i = 0; i < a.views; ++i) {
    const float angle = 2.0f * 3.14159265f * float(i) / float(std::max(a.views, 1)) * (a.views <= 3 ? 0.75f : 1.0f);
    const View v = viewCenteredOn(b.center(), {std::sin(angle), 0.0f, std::cos(angle)}, b.size().y * 1.2f);
    photos.push_back(uploadBakePhoto(ctx, noisePhoto(a.width, a.height, unsigned(i))));
    views.push_back({makeViewProjection(v, a.width, a.height), &photos.back()});
  }
  Baker baker(ctx);
  BakeSettings settings;
  settings.size = a.size;
  std::vector<double> wall, device;
  for (int r = 0; r < a.repeats + 1; ++r) {
    const auto t = std::chrono::steady_clock::now();
    const BakeResult result = baker.bake(head.skin, head.skin, cylinder, views, settings);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
    if (r == 0) continue;  // warm-up
    wall.push_back(ms);
    if (result.gpuMs) device.push_back(*result.gpuMs);
  }
  std::printf(
      "bake %ux%u from %d views of %dx%d on %s: median %.1f ms wall, %.1f ms GPU (min %.1f, max %.1f, %d runs)\n",
      a.size, a.size, a.views, a.width, a.height, ctx.device().info().properties.deviceName, median(wall),
      median(device), *std::min_element(wall.begin(), wall.end()), *std::max_element(wall.begin(), wall.end()),
      a.repeats);
  return validationExit(ctx);
}

}  // namespace

Command addBenchBakeCommand(CLI::App& app, const GlobalOptions& global) {
  auto a = std::make_shared<BakeBenchArgs>();
  CLI::App* sub = app.add_subcommand("bench-bake", "Time the GPU bake alone (median of repeated runs)");
  sub->add_option("--size", a->size, "Map size")->check(CLI::Range(64, 8192));
  sub->add_option("--views", a->views, "Number of views")->check(CLI::Range(1, 64));
  sub->add_option("--photo-width", a->width, "Photo width")->check(CLI::Range(16, 16384));
  sub->add_option("--photo-height", a->height, "Photo height")->check(CLI::Range(16, 16384));
  sub->add_option("--repeats", a->repeats, "Timed runs")->check(CLI::Range(1, 1000));
  sub->footer("Examples:\n  facestyler bench-bake\n  facestyler bench-bake --size 4096 --views 3 --repeats 10");
  return {sub, [&global, a] { return runBakeBench(global, *a); }};
}

}  // namespace facestyler::cli
