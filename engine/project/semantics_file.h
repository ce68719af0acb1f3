// The semantic JSON file of a generic head (docs/guide/reconstruct.md, "Generic heads"): where
// each of the 84 FDPs lies on the mesh, and optionally the eyeball centres.
//
// {
//   "format": "facestyler-head-semantics", "version": 1,
//   "fdp": { "2.1": [x, y, z], "9.3": [x, y, z], ... all 84 },
//   "eye_centers": { "left": [x, y, z], "right": [x, y, z] }        (optional: from the eye meshes)
// }
#pragma once

#include "fdp/feature_points.h"

#include <glm/glm.hpp>

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace facestyler {

struct HeadSemantics {
  std::array<glm::vec3, kFaceFdpCount> fdp{};
  struct EyeCenters {
    glm::vec3 left{0.0f}, right{0.0f};
  };
  std::optional<EyeCenters> eyeCenters;
};

// Throws Error(Format) naming `fileName` (and the JSON parser's line and column).
HeadSemantics parseSemantics(std::string_view text, const std::string& fileName);
HeadSemantics readSemantics(const std::filesystem::path& path);  // at most 16 MiB
std::string formatSemantics(const HeadSemantics& semantics);

}  // namespace facestyler
