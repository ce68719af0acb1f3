// A photograph's light, estimated from the skin it shows: second-order
// spherical harmonics (9 coefficients a channel) fitted to the seen skin's
// colours against the calibrated head's normals, so the bake can divide the
// light out (an albedo map) and the renderers put a light back in.
//
// Samples: points on the skin's triangles in the face's skin regions
// (forehead, nose, cheeks, chin; not brows, lids, lips, ears, scalp or neck)
// that the view sees (visibility and facing from the bake's weights) and the
// person mask keeps. The fit is iteratively reweighted (Tukey's biweight on
// the luminance residual, tighter above the fit than below it), so glasses'
// frames, brows, a beard, stray hair and specular highlights weigh nothing,
// with a mild ridge on the directional bands (one view sees half the sphere).
// The light is scaled so E averages 1 over the skin kept: the albedo keeps the
// photograph's overall brightness and colour balance.
#pragma once

#include "head/generic_head.h"
#include "image/image.h"
#include "project/lighting_file.h"
#include "projection/view_projection.h"

#include <span>
#include <string>

namespace facestyler {

struct LightFitOptions {
  size_t minSamples = 400;    // fewer usable skin samples: no delighting
  int iterations = 10;        // reweighting rounds
  float shadingFloor = 0.3f;  // E below this (of the skin's mean) is not divided out further
  // Another photograph's light (the front's) this one's directional terms
  // are drawn towards, as strongly as `priorWeight` of the samples' own
  // weight: photographs of one sitting share a light, and a side view sees
  // too little skin to tell its light from the skin's own shading alone.
  const ShLight* prior = nullptr;
  float priorWeight = 2.0f;
};

struct LightFit {
  ViewLighting lighting;  // the light (flat when not delit), samples kept, residual
  // How the bake divides it out: E no lower than `shadingFloor`, and no seen
  // texel's albedo (linear) above `albedoCap` (highlights not made stains).
  float shadingFloor = 0.3f;
  glm::vec3 albedoCap{1.0f};
  // The share of the skin's variation the light explains beyond a flat level
  // (below 0.1 the light is taken as flat; in full from 0.3).
  float explained = 0.0f;
  std::string note;  // why the photograph is not delit (empty when it is)
};

// `photo`: the view's photograph (sRGB bytes; alpha = person mask, or opaque),
// `visibility`: per skin vertex, the view's raw weight (0 = not seen).
LightFit fitViewLight(const GenericHead& head, const ViewProjection& view, const Image8& photo,
                      std::span<const float> visibility, const LightFitOptions& options = {});

// One photograph as the light sees it: its view, pixels and the skin's visibility in it.
struct LitPhoto {
  const ViewProjection* view = nullptr;
  const Image8* photo = nullptr;
  std::span<const float> visibility;
  ShLight light;
};

// The level of `photo`'s light matched to `reference`'s: each fit makes its
// own light average 1 over the skin it sees, so a view that sees the shadowed
// side would read its skin as darker than the front does. Where both see the
// same skin (skin vertices each sees well), the light is scaled (per channel,
// the median ratio) so both give it one albedo. Returns the scale (1 where
// they share too little skin).
glm::vec3 matchLightLevel(const GenericHead& head, LitPhoto& photo, const LitPhoto& reference);

}  // namespace facestyler
