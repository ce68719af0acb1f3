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

#include "image/image.h"

#include <glm/glm.hpp>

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
  // A light attached to the world (the photographs and the new views alike):
  // ambient plus this share from `lightDirection`; 0 = unlit.
  float directional = 0.0f;
  glm::vec3 lightDirection{0.5f, 0.45f, 0.75f};
  float cameraYaw = 0.0f;  // degrees: the photographs taken this far round (a turned head)
};

// (a) three views, (b) one front view, (c) textured background (with and
// without masks), (d) perspective at 0.5 m and 1 m (focal length given),
// (e) 1.5 mm feature-point noise, (f) a directional light plus ambient
// attached to the world, three views and one, (g) one photograph of the head
// turned 25 degrees.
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

// A new view compared: `reference` (the person rendered) against `result`
// (the reconstruction), both over the key colour (255, 0, 255) where nothing
// is drawn. `yaw` and `pitch` are left for the caller.
NovelView compareViews(const Image8& reference, const Image8& result);

// The colour difference (CIEDE2000) across the boundary between what the
// photographs saw and what was filled, in a face map: in windows along the
// boundary, the mean colour of the seen texels within a few texels of it
// against the filled ones'; and across the map's wrap-around (its left and
// right edges), row window by row window.
struct SeamStats {
  double median = 0.0, p95 = 0.0;  // across the seen/filled boundary
  double wrapP95 = 0.0, wrapMedian = 0.0;
  size_t windows = 0;
};
// `map`: alpha 255 where seen (the bake's face map); `surface`: one byte a
// texel, non-zero where the head's surface covers it (empty: everywhere).
// Only unseen regions of at least half a percent of the map count (the eyes'
// openings, nostrils and the lip line, where the surface is hidden or gone,
// are no seam anyone sees).
SeamStats measureSeams(const Image8& map, const std::vector<uint8_t>& surface = {});

struct RealismResult {
  RealismCondition condition;
  std::vector<NovelView> views;           // yaw 0, +-30, +-45, +-60; pitch +-20
  double psnrAt30 = 0.0, ssimAt30 = 0.0;  // mean of yaw -30 and +30
  double psnrAt45 = 0.0, psnrAt60 = 0.0;  // likewise
  SeamStats seams;
  double leakedFraction = 0.0;  // seen face-map texels holding background colour
  double leakedAnywhere = 0.0;  // all face-map texels (seen or filled) holding background colour
  double seenFraction = 0.0;    // texels some photograph saw
  double darkMax = 0.0;         // the largest dark-rim share of any new view
  double buildMs = 0.0;
};

// `workDir` receives the photographs, masks, project, and the renders
// (reference and result side by side per view).
RealismResult evaluateRealism(gpu::Context& ctx, const GenericHead& generic, const RealismCondition& condition,
                              const std::filesystem::path& workDir, uint32_t mapSize = 1024);

// A real portrait through init and bake: the seams of its face map, how its
// hair reads, and how much of the head's back silhouette (seen from behind,
// yaw 180) the hair covers.
struct PortraitResult {
  std::string name;
  SeamStats seams;
  std::string hairStyle, hairEvidence;
  double hairCoverBack = 0.0;  // share of the head's silhouette from behind that hair covers
  double buildMs = 0.0;
};
PortraitResult evaluatePortrait(gpu::Context& ctx, const GenericHead& generic, const std::string& name,
                                const std::filesystem::path& photo, const std::filesystem::path& workDir,
                                uint32_t mapSize = 1024);

}  // namespace facestyler::bench
