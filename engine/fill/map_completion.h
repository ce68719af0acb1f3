// The unseen part of a cylinder map, completed (on the CPU, in linear-light
// albedo): what the photographs saw well is kept; what they saw only in part
// or not at all is filled so that it meets every seen texel without a step,
// across the map's wrap-around too (its left and right edges are one line at
// the back of the head), and carries texture rather than one flat colour.
//
// 1. The guide: where a texel's mirror image (u -> 1 - u: the head is nearly
//    symmetric) was seen well, the mirror's colour (fading out within a
//    hundredth or two of the width of the midline, where the mirror is beside
//    the texel and brings only its edges); elsewhere the prior
//    colour plus detail synthesized from the seen texels `detailSource`
//    marks (skin, hair): their high frequencies, copied in windowed patches
//    into two periodic tiles of unrelated sizes (variance kept), summed.
//    Where `cover` says another surface lies over the map (the hair over the
//    scalp), the guide turns to that surface's colour instead, so the fill
//    continues the edges the photograph shows there (a hairline, a cap's rim)
//    rather than blurring them into the skin.
// 2. The membrane: the difference between the seen texels and the guide,
//    spread over the gaps by a screened Laplace solve (periodic across the
//    wrap-around; multigrid from coarse to fine), so guide + difference meets
//    every seen texel at the boundary and fades to the guide far from it.
// 3. The reflection: within a 48th of the width of a large gap's boundary
//    (a 200th of the map or more: the sides, the back, under the chin), the
//    fill turns into the seen side's mirror image across the boundary, so a
//    shadow line or a hairline the photograph ends on is mirrored rather
//    than cut off, and the colours a few texels either side agree.
// 4. Each texel: confidence x its photographs' colour + (1 - confidence) x
//    the fill. By a large gap's boundary a grazing texel (seen, but not
//    well) whose photographs stray from the mirror image (their colours
//    averaged over about 8 texels of a 1024 map, so the skin's grain does
//    not count: from 12% of its level on, wholly from 30%) keeps less of
//    them: that is the photograph's own edge there (the shadow under a jaw,
//    the background beside a cheek, a highlight on the crown), not skin.
// The fill is worked out at up to `workingSide` texels a side and
// interpolated; the seen texels stay as they are at full size, except islands
// of them under a 200th of the map (an ear's rim seen at a grazing angle),
// which the fill runs over, keeping half their weight.
#pragma once

#include "image/image.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace facestyler {

// A weight per texel of a square lattice over the map (bilinear, wrapping in
// x): how much of another colour the guide takes there.
struct CompletionCover {
  int size = 0;               // texels a side; 0: none
  std::vector<float> weight;  // size x size, in [0, 1]
  glm::vec3 colour{0.0f};     // linear
};

struct CompletionOptions {
  // What the fill fades to far from everything seen (linear light); none:
  // the mean of what was seen.
  std::optional<glm::vec3> prior;
  bool mirror = true;         // the map is left-right symmetric about its middle
  float detail = 1.0f;        // strength of the synthesized detail (0: none)
  float reach = 1.0f / 6;     // how far (of the width) the seen colours carry into the prior
  float reflect = 1.0f / 48;  // how far (of the width) the seen side is mirrored across a large gap's boundary (0: not)
  bool vertical = false;      // detail patches keep their orientation (strands): no flips
  int workingSide = 1024;     // the fill's resolution at most
  float detailScale = 0.0f;   // the detail's coarsest scale (blur sigma, working texels); 0: width / 512
  uint32_t seed = 1;
  CompletionCover cover;  // none by default
};

struct CompletionStats {
  double seen = 0, mirrored = 0, detailed = 0;  // shares of the map's texels
};

// `map`: encoded as the bake writes it (the square root of linear light),
// alpha = confidence (255: seen well). `detailSource`: one byte a texel of
// `map` (non-zero: its detail may be copied), or empty. Returns the completed
// map, encoded likewise, alpha as given. Error(InvalidInput) for a
// `detailSource` of another size.
Image8 completeMap(const Image8& map, std::span<const uint8_t> detailSource, const CompletionOptions& options,
                   CompletionStats* stats = nullptr);

// Encoding of the bake's maps: 8-bit value <-> linear light (its square).
float decodeMapValue(uint8_t v);
uint8_t encodeMapValue(float linear);

}  // namespace facestyler
