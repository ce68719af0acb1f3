// The synthetic round trip under real conditions (issue: real photographs):
// a reference person who differs from the generic head (other proportions and
// a shape the feature points do not pin down) with a skin-like texture is
// photographed — three views or one, orthographic or a phone at 0.5 m / 1 m,
// over a plain or a textured background, its feature points exact or noisy —
// and the whole reconstruction (buildHead, with automatic person masks over a
// textured background) is run on those files. The result and the reference
// are rendered unlit from new angles and compared: PSNR and SSIM over the
// pixels both cover, dark rims (pixels far darker than the person's), and the
// share of seen face-map texels that took background colour.
#pragma once

#include "head/generic_head.h"

#include <filesystem>
#include <string>
#include <vector>

namespace facestyler::gpu {
class Context;
}

namespace facestyler::bench {

struct RealismCondition {
  std::string name;
  int views = 3;            // 3: front, left, right; 1: front only
  float distance = 0.0f;    // camera distance from the head (m); 0 = orthographic
  bool background = false;  // textured, coloured background instead of a plain dark one
  bool masks = true;        // segment the photos, as `facestyler init` does
  float noiseMm = 0.0f;     // feature-point noise, standard deviation per axis
};

// (a) three views, (b) one front view, (c) textured background (with and
// without masks), (d) perspective at 0.5 m and 1 m (focal length given),
// (e) 1.5 mm feature-point noise.
std::vector<RealismCondition> standardConditions();

struct NovelView {
  float yaw = 0.0f, pitch = 0.0f;  // degrees
  double psnr = 0.0, ssim = 0.0;
  double overlap = 0.0;  // intersection over union of the two silhouettes
  // Dark rims: the share of the pixels inside both silhouettes (a pixel in from
  // their edges) that came out darker than 0.6 of the person's luminance there
  // (ear folds, the lip line, eye corners and silhouettes that took background).
  double dark = 0.0;
};

struct RealismResult {
  RealismCondition condition;
  std::vector<NovelView> views;           // yaw 0, +-30, +-60; pitch +-20
  double psnrAt30 = 0.0, ssimAt30 = 0.0;  // mean of yaw -30 and +30
  double leakedFraction = 0.0;            // seen face-map texels holding background colour
  double leakedAnywhere = 0.0;            // all face-map texels (seen or filled) holding background colour
  double seenFraction = 0.0;              // texels some photograph saw
  double darkMax = 0.0;                   // the largest dark-rim share of any new view
  double buildMs = 0.0;
};

// `workDir` receives the photographs, masks, project, and the renders
// (reference and result side by side per view).
RealismResult evaluateRealism(gpu::Context& ctx, const GenericHead& generic, const RealismCondition& condition,
                              const std::filesystem::path& workDir, uint32_t mapSize = 1024);

}  // namespace facestyler::bench
