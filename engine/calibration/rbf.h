// Radial basis function interpolation with an affine part:
//   f(x) = sum_i w_i * phi(|x - c_i|) + A x + b,   phi(r) = r  (3D biharmonic)
// exact at the control points, smooth, and reproducing any affine map
// exactly (so a pure change of proportions deforms without folding).
#pragma once

#include <glm/glm.hpp>

#include <span>
#include <vector>

namespace facestyler {

class RbfDeformation {
public:
  // Throws Error(InvalidInput) when the system is singular (duplicate or
  // coplanar control points).
  RbfDeformation(std::span<const glm::vec3> controls, std::span<const glm::vec3> targets);

  glm::vec3 operator()(const glm::vec3& p) const;
  // The affine part (A, b): its determinant tells a mirror or collapse.
  const glm::mat3& linear() const { return linear_; }
  const glm::vec3& translation() const { return translation_; }

private:
  std::vector<glm::dvec3> controls_;
  std::vector<glm::dvec3> weights_;
  glm::mat3 linear_{1.0f};
  glm::vec3 translation_{0.0f};
  glm::dmat3 linearD_{1.0};
  glm::dvec3 translationD_{0.0};
};

}  // namespace facestyler
