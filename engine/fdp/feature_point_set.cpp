#include "fdp/feature_point_set.h"

#include "core/error.h"

namespace facestyler {

std::optional<glm::vec3>& FeaturePointSet::operator[](FdpId id) {
  if (auto i = faceFdpIndex(id)) return face[*i];
  if (auto i = hairPointIndex(id)) return hair[*i];
  throw Error(ErrorKind::InvalidInput, "unknown feature point " + toString(id));
}

const std::optional<glm::vec3>& FeaturePointSet::operator[](FdpId id) const {
  return const_cast<FeaturePointSet&>(*this)[id];
}

glm::vec3 FeaturePointSet::at(FdpId id) const {
  const auto& p = (*this)[id];
  if (!p) throw Error(ErrorKind::InvalidInput, "feature point " + toString(id) + " is missing");
  return *p;
}

}  // namespace facestyler
