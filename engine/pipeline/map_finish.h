// The bake's maps finished: what the photographs did not see well completed
// in albedo (fill/map_completion.h: mirror, detail from the person's own skin
// or hair, the membrane), and the albedo shaded again by the front
// photograph's light for the files that carry shading (face.png, for the
// thesis's tools), with the bake's confidence as a grey map (coverage.png).
#pragma once

#include "bake/baker.h"
#include "fill/map_completion.h"
#include "head/generic_head.h"
#include "image/image.h"
#include "project/lighting_file.h"
#include "projection/cylinder.h"

#include <optional>

namespace facestyler {

struct FinishedMap {
  Image8 albedo;          // encoded as the bake's maps (square root of linear); alpha 255 where seen well, else 0
  Image8 shaded;          // the albedo times the light at each texel's normal; same alpha
  Image8 coverage;        // the bake's confidence, 8-bit grey (255 = seen well, 0 = filled)
  CompletionStats stats;  // shares of texels seen, mirrored, given detail
};

struct FinishOptions {
  // Face: regions of the skin whose seen texels lend their detail (forehead,
  // cheeks, chin); none given: every seen texel (hair).
  const std::vector<Region>* regions = nullptr;
  bool mirror = true;              // the map is left-right symmetric (CompletionOptions::mirror)
  std::optional<glm::vec3> prior;  // linear; none: the median of the detail texels
  bool vertical = false;           // detail keeps its orientation (hair strands)
  float detail = 0.9f;
  float detailScale = 0.0f;  // CompletionOptions::detailScale
  uint32_t seed = 1;
  // Hair: the alpha of the finished albedo is the hair's opacity instead of
  // "seen": seen texels nearer `transparentNear` (the skin's colour, linear)
  // than the prior become transparent (where the mesh overhangs the forehead
  // or a parting), and towards the shell's edge (`edge`, per vertex of the
  // surface: 0 on the hairline) the hair thins out in strands.
  const std::vector<float>* edge = nullptr;
  std::optional<glm::vec3> transparentNear;
  // Face: the hair shell over the scalp (its `edge` as above) and the hair's
  // colour (linear). Under the shell the fill turns to the hair's colour, so a
  // hairline or a cap's rim the photograph shows is continued around the head
  // (CompletionOptions::cover), and the skin shows no bald crown where the
  // shell thins out.
  const TriangleMesh* cover = nullptr;
  const std::vector<float>* coverEdge = nullptr;
  std::optional<glm::vec3> coverColour;
};

// `albedo` shaded by `light` at each texel's normal, the texels found through
// `mesh`'s uv (u past 1 wraps around); texels no triangle covers stay as they are.
Image8 shadeMap(const Image8& albedo, const TriangleMesh& mesh, const ShLight& light);

FinishedMap finishMap(const BakeResult& baked, const TriangleMesh& surface, const CylinderProjection& cylinder,
                      const ShLight& light, const FinishOptions& options);

}  // namespace facestyler
