#include "projection/view_projection.h"
#include "bench.h"
#include "calibration/calibrate.h"
#include "core/error.h"
#include "gpu/context.h"
#include "image/image_io.h"
#include "mesh/mesh_ops.h"
#include "pipeline/head_builder.h"

#include <random>

namespace facestyler::bench {
namespace {

// Photographs for the bake benchmark: 1612 x 1368 (the size), content irrelevant to timing.
void writePhoto(const std::filesystem::path& path, unsigned seed) {
  Image8 img(1612, 1368);
  std::mt19937 rng(seed);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      uint8_t* p = img.at(x, y);
      p[0] = uint8_t((x / 16 + y / 16 + seed) % 2 ? 200 : 60);
      p[1] = uint8_t(rng() >> 24);
      p[2] = uint8_t((x + y) & 255);
      p[3] = 255;
    }
  saveImage(path, img);
}

}  // namespace

std::vector<BakeCell> runBakeBench(gpu::Context& ctx, const Settings& s,
                                   const std::function<void(const BakeCell&)>& done) {
  namespace fs = std::filesystem;
  const GenericHead& generic = *s.generic;
  const FdpFile fdp = readFdpFile(s.bakeProjectFdp);
  const CalibratedHead calibrated = calibrate(generic, fdp.points);
  const Bounds b = boundsOf(calibrated.head.skin);
  const fs::path dir = s.output / "bake_project";
  fs::create_directories(dir);
  writeFdpFile(dir / "bench.fdp", fdp);
  const glm::vec3 cameras[] = {{0, 0, 1}, {1, 0, 0}, {-1, 0, 0}, {0, 0, -1}, {0, 1, 0.2f}};
  int maxViews = 0;
  for (int v : s.bakeViews) maxViews = std::max(maxViews, v);
  for (int i = 0; i < std::min(maxViews, 5); ++i) writePhoto(dir / ("view" + std::to_string(i) + ".jpg"), unsigned(i));

  std::vector<BakeCell> cells;
  for (uint32_t size : s.bakeSizes)
    for (int views : s.bakeViews) {
      Project p;
      for (int i = 0; i < views; ++i) {
        View v = viewCenteredOn(b.center(), cameras[i % 5], b.size().y * 1.3f);
        v.name = "view " + std::to_string(i);
        v.fdp = "bench.fdp";
        v.image = "view" + std::to_string(i % 5) + ".jpg";
        p.views.push_back(v);
      }
      const fs::path project = dir / ("bench_" + std::to_string(views) + ".fsp");
      writeFsp(project, p);
      BakeRequest request;
      request.project = project;
      request.options.faceMapSize = size;
      request.options.hairMapSize = std::max(256u, size / 2);
      request.options.previews = false;
      request.output = dir / "out";
      const BakedHead build = bakeHead(ctx, generic, request);
      BakeCell c;
      c.size = size;
      c.views = views;
      c.loadMs = build.timings.loadMs;
      c.calibrateMs = build.timings.calibrateMs;
      c.gpuBakeMs = build.timings.gpuBakeMs;
      c.writeMs = build.timings.writeMs;
      c.totalMs = build.timings.totalMs;
      cells.push_back(c);
      if (done) done(c);
    }
  return cells;
}

}  // namespace facestyler::bench
