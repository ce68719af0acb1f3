#include "calibration/rbf.h"

#include "core/error.h"

#include <Eigen/Dense>

#include <cmath>

namespace facestyler {

RbfDeformation::RbfDeformation(std::span<const glm::vec3> controls, std::span<const glm::vec3> targets) {
  if (controls.size() != targets.size()) throw Error(ErrorKind::InvalidInput, "RBF: controls and targets differ in count");
  const size_t n = controls.size();
  if (n < 4) throw Error(ErrorKind::InvalidInput, "RBF: at least 4 control points are needed");
  controls_.reserve(n);
  for (const glm::vec3& c : controls) controls_.emplace_back(c);

  // [ Phi  P ] [w]   [t]
  // [ P^T  0 ] [a] = [0]     P = [x y z 1]
  const Eigen::Index m = Eigen::Index(n) + 4;
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(m, m);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, 3);
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j)
      system(Eigen::Index(i), Eigen::Index(j)) = glm::length(controls_[i] - controls_[j]);
    for (int k = 0; k < 3; ++k) {
      system(Eigen::Index(i), Eigen::Index(n) + k) = controls_[i][k];
      system(Eigen::Index(n) + k, Eigen::Index(i)) = controls_[i][k];
      rhs(Eigen::Index(i), k) = targets[i][k];
    }
    system(Eigen::Index(i), Eigen::Index(n) + 3) = 1.0;
    system(Eigen::Index(n) + 3, Eigen::Index(i)) = 1.0;
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(system);
  if (lu.rank() < m)
    throw Error(ErrorKind::InvalidInput,
                "RBF: feature points are degenerate (duplicates, or all in one plane); the deformation is undefined");
  const Eigen::MatrixXd solution = lu.solve(rhs);
  const double residual = (system * solution - rhs).norm() / std::max(rhs.norm(), 1e-12);
  if (!std::isfinite(residual) || residual > 1e-6)
    throw Error(ErrorKind::InvalidInput, "RBF: feature points are too close together to solve accurately");
  weights_.resize(n);
  for (size_t i = 0; i < n; ++i)
    weights_[i] = {solution(Eigen::Index(i), 0), solution(Eigen::Index(i), 1), solution(Eigen::Index(i), 2)};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) linearD_[c][r] = solution(Eigen::Index(n) + c, r);  // column-major glm
    translationD_[r] = solution(Eigen::Index(n) + 3, r);
  }
  linear_ = glm::mat3(linearD_);
  translation_ = glm::vec3(translationD_);
}

glm::vec3 RbfDeformation::operator()(const glm::vec3& p) const {
  const glm::dvec3 x(p);
  glm::dvec3 out = linearD_ * x + translationD_;
  for (size_t i = 0; i < controls_.size(); ++i) out += weights_[i] * glm::length(x - controls_[i]);
  return glm::vec3(out);
}

}  // namespace facestyler
