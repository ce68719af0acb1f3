// Reconstruction quality under real conditions (bench/realism.h): the floors
// the benchmark reports, held by a test. A synthetic person (other proportions
// and shape than the generic head, a skin-like texture) is photographed under
// each condition, reconstructed by the whole pipeline, and compared from new
// angles. PSNR at +-30 degrees over the pixels both renders cover.
#include "bench/realism.h"
#include "gpu_test.h"
#include "head/generic_head.h"

#include <map>

using namespace facestyler;
using facestyler::test::GpuTest;

class Realism : public GpuTest {};

TEST_F(Realism, NewViewsMeetTheFloorsUnderRealConditions) {
  const GenericHead generic = loadMakeHumanHead();
  std::map<std::string, bench::RealismResult> r;
  for (const bench::RealismCondition& c : bench::standardConditions()) {
    r[c.name] = bench::evaluateRealism(ctx(), generic, c, test::artifactDir() / "realism" / c.name);
    std::printf(
        "%-24s PSNR at +-30: %.2f dB, SSIM %.3f, leaked %.3f%% of %.1f%% seen texels (%.3f%% of all), dark %.4f%%\n",
        c.name.c_str(), r[c.name].psnrAt30, r[c.name].ssimAt30, 100.0 * r[c.name].leakedFraction,
        100.0 * r[c.name].seenFraction, 100.0 * r[c.name].leakedAnywhere, 100.0 * r[c.name].darkMax);
    for (const bench::NovelView& v : r[c.name].views) {
      EXPECT_GT(v.overlap, 0.9) << c.name << " yaw " << v.yaw << " pitch " << v.pitch;  // the shapes agree
      EXPECT_GT(v.ssim, 0.6) << c.name << " yaw " << v.yaw << " pitch " << v.pitch;
    }
  }
  EXPECT_GE(r["a_three_views"].psnrAt30, 33.0);
  EXPECT_GE(r["b_one_front_view"].psnrAt30, 24.0);
  EXPECT_GE(r["d_perspective_0.5m"].psnrAt30, 31.0);
  EXPECT_GE(r["e_noise_1.5mm"].psnrAt30, 31.0);
  EXPECT_LE(r["c_background_masked"].leakedFraction, 0.005);
  // No dark rims at ear folds, the lip line, eye corners or silhouettes: from
  // every new angle, under every masked condition.
  for (const auto& [name, result] : r)
    if (result.condition.masks) EXPECT_LE(result.darkMax, 0.001) << name;
  // The rim measure sees rims: unmasked, the background's darker squares reach
  // the silhouettes' texels (a few dozen pixels of one new view).
  EXPECT_GT(r["c_background_unmasked"].darkMax, 0.0002);
  // The leak measure sees a background: without masks it reaches the map (the
  // filled texels: grazing views fade into the fill, and unmasked, the fill
  // takes the background in).
  EXPECT_GT(r["c_background_unmasked"].leakedAnywhere, 2.0 * r["c_background_masked"].leakedAnywhere + 0.002);
}
