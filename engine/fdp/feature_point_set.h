// One FDP set: the 84 face points and the 101 hair points of one head, in
// model space. The domain's value type: files (project/), calibration,
// FAPUs, the iris and the automatic placement all speak it.
#pragma once

#include "fdp/feature_points.h"

#include <glm/glm.hpp>

#include <array>
#include <optional>

namespace facestyler {

// A missing point is nullopt.
struct FeaturePointSet {
  std::array<std::optional<glm::vec3>, kFaceFdpCount> face{};
  std::array<std::optional<glm::vec3>, kHairPointCount> hair{};

  std::optional<glm::vec3>& operator[](FdpId id);
  const std::optional<glm::vec3>& operator[](FdpId id) const;
  glm::vec3 at(FdpId id) const;  // throws for a missing point
};

}  // namespace facestyler
