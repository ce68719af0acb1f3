#include "track/fap_fit.h"

#include "core/error.h"
#include "fap/fap_table.h"
#include "landmarks/auto_place.h"

#include <Eigen/Dense>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace facestyler {

namespace {

// An expression FAP as the fit sees it: its range, and the step that counts
// as one unit of the prior (about a third of a full motion).
struct FapBound {
  int number;
  float lo, hi, scale;
  int alias = 0;  // the outer lip's twin, moved with it (MPEG-4 streams move the two lip contours together)
};

const std::vector<FapBound>& expressionBounds() {
  static const std::vector<FapBound> bounds = {
      {3, 0, 1400, 400},         // open_jaw
      {4, -500, 500, 150, 51},   // lower_t_midlip (and _o)
      {5, -600, 600, 150, 52},   // raise_b_midlip (and _o)
      {6, -400, 500, 150, 53},   // stretch_l_cornerlip (and _o)
      {7, -400, 500, 150, 54},   // stretch_r_cornerlip (and _o)
      {12, -500, 500, 150, 59},  // raise_l_cornerlip (and _o)
      {13, -500, 500, 150, 60},  // raise_r_cornerlip (and _o)
      {31, -400, 500, 150},      // raise_l_i_eyebrow
      {32, -400, 500, 150},      // raise_r_i_eyebrow
      {33, -400, 500, 150},      // raise_l_m_eyebrow
      {34, -400, 500, 150},      // raise_r_m_eyebrow
      {35, -400, 500, 150},      // raise_l_o_eyebrow
      {36, -400, 500, 150},      // raise_r_o_eyebrow
  };
  return bounds;
}

constexpr float kPriorWeight = 0.25f;     // per expression FAP, against residuals in % of the inter-ocular distance
constexpr float kRotationStep = 1000.0f;  // AU per parameter unit (0.01 rad)
constexpr float kTranslationStep = 0.01f;
constexpr float kMaxRotation = 150000.0f;  // 1.5 rad

constexpr float kOutlineWeight = 0.15f;
constexpr float kLandmarkDepth = 0.75f;
constexpr float kChinWeight = 1.0f;

// Points no expression FAP moves: the eyes' corners and the nose.
bool isRigid(FdpId id) {
  return (id.group == 3 && (id.index == 7 || id.index == 8 || id.index == 11 || id.index == 12)) || id.group == 9;
}

// close_t_*_eyelid from an eye's opening: 0 at the person's open eye,
// 1024 (the lid gap) at their shut one, negative wide open.
float lidClosure(float opening, float open, float shut) {
  return std::clamp((open - opening) / (open - shut) * 1024.0f, -300.0f, 1100.0f);
}

bool isMouth(FdpId id) { return (id.group == 2 && id.index >= 2 && id.index <= 9) || id.group == 8; }

glm::vec3 toCamera(const glm::vec3& model, const glm::vec3& t) {
  return {model.x + t.x, -model.y + t.y, -model.z + t.z};
}

}  // namespace

float eyeOpening(const Landmarks68& lm, int first) {
  const auto p = [&](int k) { return lm[size_t(first) + size_t(k)]; };
  const float width = std::max(glm::length(p(3) - p(0)), 1.0f);
  return 0.5f * (glm::length(p(1) - p(5)) + glm::length(p(2) - p(4))) / width;
}

float facingOpening(float opening, const FittedFace& face) {
  // A turn narrows the eye's width, a nod its gap: both undone.
  const float pitch = face.faps[47] * Fapu::AU, yaw = face.faps[48] * Fapu::AU;
  return opening * std::max(std::cos(yaw), 0.5f) / std::max(std::cos(pitch), 0.5f);
}

void FapFitter::setNeutralEyeOpening(float left, float right, float leftShut, float rightShut) {
  neutralOpening_[0] = std::max(left, 0.05f);
  neutralOpening_[1] = std::max(right, 0.05f);
  shutOpening_[0] = std::clamp(leftShut, 0.0f, 0.9f * neutralOpening_[0]);
  shutOpening_[1] = std::clamp(rightShut, 0.0f, 0.9f * neutralOpening_[1]);
}

const std::vector<int>& fittedExpressionFaps() {
  static const std::vector<int> numbers = [] {
    std::vector<int> n;
    for (const FapBound& b : expressionBounds()) {
      n.push_back(b.number);
      if (b.alias) n.push_back(b.alias);
    }
    for (int lid : {19, 20, 21, 22}) n.push_back(lid);
    return n;
  }();
  return numbers;
}

FapFitter::FapFitter(const GenericHead& head, const AnimationRig& rig) : rig_(rig) {
  for (const LandmarkMapping& m : landmarkToFdp()) {
    const int32_t vertex = head.fdpVertex[fdpIndex(m.fdp)];
    if (vertex == kOffSurface || size_t(vertex) >= rig.influences.size()) continue;
    Point p;
    p.rest = head.skin.vertices[size_t(vertex)].position;
    p.influences = rig.influences[size_t(vertex)];
    p.landmarks = m.landmarks;
    p.mouth = isMouth(m.fdp);
    // The jaw line's side points are the face's outline: they slide with the turn.
    // The jaw's outline (2.11-2.14) slides over the skin as the head turns:
    // little say in the expression, none in the pose. The chin (2.1) slides
    // less, and only it tells the jaw's opening from the lower lip's rise.
    if (m.fdp.group == 2 && m.fdp.index >= 11) p.weight = kOutlineWeight;
    if (m.fdp.group == 2 && m.fdp.index == 1) p.weight = kChinWeight;
    // In the pose's fit: the points no expression moves in full, the brows and
    // lips a little, the outline and the lids (which a blink drags) not at all.
    const bool lid = m.fdp.group == 3 && m.fdp.index <= 6;
    p.rigidWeight =
        isRigid(m.fdp) ? 1.0f : (p.weight < 1.0f || lid || (m.fdp.group == 2 && m.fdp.index == 1) ? 0.0f : 0.3f);
    points_.push_back(p);
  }
  // dlib's landmarks move with a turn as points on a face about three
  // quarters as deep as the head's own feature points would (measured on
  // renders of our heads at known turns: docs/guide/track.md), so the model
  // the pose is fitted with is that much shallower about the face's middle.
  {
    float c = 0.0f;
    for (const Point& p : points_) c += p.rest.z;
    c /= float(points_.size());
    for (Point& p : points_) p.rest.z = c + kLandmarkDepth * (p.rest.z - c);
  }
  if (points_.size() < 20)
    throw Error(ErrorKind::InvalidInput, "the head has too few feature points on its skin to track a face");
  offsets_.assign(points_.size(), glm::vec3(0.0f));
  interocularModel_ = std::max(glm::length(head.point({3, 5}) - head.point({3, 6})), 0.01f);
}

void FapFitter::setNeutralOffsets(const std::vector<glm::vec3>& offsets) {
  if (offsets.size() != points_.size()) throw Error(ErrorKind::InvalidInput, "neutral offsets: wrong count");
  offsets_ = offsets;
}

glm::vec2 FapFitter::projectPoint(size_t i, const FapValues& values, const glm::vec3& t,
                                  const TrackCamera& camera) const {
  const glm::vec3 p = deformPoint(points_[i].rest + offsets_[i], points_[i].influences, rig_, values);
  const glm::vec3 c = toCamera(p, t);
  const float z = std::max(c.z, 1e-3f);
  return camera.centre + camera.focalPx * glm::vec2(c.x, c.y) / z;
}

std::vector<glm::vec2> FapFitter::observed(const Landmarks68& landmarks) const {
  std::vector<glm::vec2> out;
  for (const Point& p : points_) {
    glm::vec2 s(0.0f);
    for (int l : p.landmarks) s += landmarks[size_t(l)];
    out.push_back(s / float(p.landmarks.size()));
  }
  return out;
}

std::vector<glm::vec2> FapFitter::project(const FittedFace& face, const TrackCamera& camera) const {
  std::vector<glm::vec2> out;
  for (size_t i = 0; i < points_.size(); ++i) out.push_back(projectPoint(i, face.faps, face.translation, camera));
  return out;
}

FittedFace FapFitter::initialFace(const std::vector<glm::vec2>& target, float iod, const TrackCamera& camera) const {
  FittedFace face;
  glm::vec2 centroid(0.0f);
  glm::vec3 restMean(0.0f);
  for (size_t i = 0; i < points_.size(); ++i) {
    centroid += target[i];
    restMean += points_[i].rest + offsets_[i];
  }
  centroid /= float(points_.size());
  restMean /= float(points_.size());
  const float depth = camera.focalPx * interocularModel_ / iod;
  const glm::vec2 xy = (centroid - camera.centre) * depth / camera.focalPx;
  face.translation = glm::vec3(xy.x - restMean.x, xy.y + restMean.y, depth + restMean.z);
  return face;
}

// Levenberg-Marquardt over the pose (rotation and translation) when `pose`,
// the expression FAPs when `expression`; the rest of `face` held.
double FapFitter::solve(const std::vector<glm::vec2>& target, float iod, const TrackCamera& camera, FittedFace& face,
                        bool pose, bool expression, Stage stage) const {
  const float toPercent = 100.0f / iod;
  const auto& bounds = expressionBounds();
  std::vector<int> params;  // 0-2 rotation, 3-5 translation, 6+k expression k
  if (pose)
    for (int k = 0; k < 6; ++k) params.push_back(k);
  if (expression)
    for (int k = 0; k < int(bounds.size()); ++k) params.push_back(6 + k);
  const int n = int(params.size());
  const size_t nPoints = points_.size();
  const int nPriors = expression ? int(bounds.size()) : 0;
  const int nResiduals = int(2 * nPoints) + nPriors;
  std::vector<float> weight(nPoints);
  for (size_t i = 0; i < nPoints; ++i) weight[i] = stage == Stage::Rigid ? points_[i].rigidWeight : points_[i].weight;

  auto get = [&](int param) -> double {
    if (param < 3) return face.faps[47 + size_t(param)] / kRotationStep;
    if (param < 6) return face.translation[param - 3] / kTranslationStep;
    const FapBound& b = bounds[size_t(param - 6)];
    return face.faps[size_t(b.number - 1)] / b.scale;
  };
  auto clampParam = [&](int param, double v) {
    if (param < 3) return std::clamp(v, double(-kMaxRotation / kRotationStep), double(kMaxRotation / kRotationStep));
    if (param == 5) return std::max(v, 0.05 / kTranslationStep);
    if (param < 6) return v;
    const FapBound& b = bounds[size_t(param - 6)];
    return std::clamp(v, double(b.lo / b.scale), double(b.hi / b.scale));
  };
  auto apply = [&](const Eigen::VectorXd& th, FittedFace& f) {
    for (int k = 0; k < n; ++k) {
      const int param = params[size_t(k)];
      if (param < 3) f.faps[47 + size_t(param)] = float(th[k]) * kRotationStep;
      else if (param < 6)
        f.translation[param - 3] = float(th[k]) * kTranslationStep;
      else {
        const FapBound& b = bounds[size_t(param - 6)];
        f.faps[size_t(b.number - 1)] = float(th[k]) * b.scale;
        if (b.alias) f.faps[size_t(b.alias - 1)] = f.faps[size_t(b.number - 1)];
      }
    }
  };
  FittedFace trial = face;
  auto residuals = [&](const Eigen::VectorXd& th, Eigen::VectorXd& r) {
    apply(th, trial);
    r.resize(nResiduals);
    for (size_t i = 0; i < nPoints; ++i) {
      const glm::vec2 d =
          (projectPoint(i, trial.faps, trial.translation, camera) - target[i]) * (toPercent * weight[i]);
      r[int(2 * i)] = d.x;
      r[int(2 * i + 1)] = d.y;
    }
    for (int k = 0; k < nPriors; ++k)
      r[int(2 * nPoints) + k] =
          std::sqrt(kPriorWeight) * trial.faps[size_t(bounds[size_t(k)].number - 1)] / bounds[size_t(k)].scale;
  };

  Eigen::VectorXd theta(n);
  for (int k = 0; k < n; ++k) theta[k] = clampParam(params[size_t(k)], get(params[size_t(k)]));
  Eigen::VectorXd r, rTry, thStep(n);
  residuals(theta, r);
  double cost = r.squaredNorm();
  double mu = 1e-2;
  Eigen::MatrixXd J(nResiduals, n);
  bool done = false;
  for (int iter = 0; iter < 12 && !done; ++iter) {
    constexpr double h = 1e-3;
    for (int k = 0; k < n; ++k) {
      thStep = theta;
      thStep[k] += h;
      residuals(thStep, rTry);
      J.col(k) = (rTry - r) / h;
    }
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    // Parameters on a bound that the gradient pushes further out are held
    // (the active set), so one FAP at its limit does not stall the others.
    std::vector<bool> held(size_t(n), false);
    for (int k = 0; k < n; ++k) {
      const double lo = clampParam(params[size_t(k)], -1e30), hi = clampParam(params[size_t(k)], 1e30);
      held[size_t(k)] = (theta[k] <= lo + 1e-9 && g[k] > 0.0) || (theta[k] >= hi - 1e-9 && g[k] < 0.0);
    }
    bool accepted = false;
    for (int tries = 0; tries < 6 && !accepted; ++tries) {
      Eigen::MatrixXd A = JtJ;
      Eigen::VectorXd rhs = -g;
      for (int k = 0; k < n; ++k) {
        A(k, k) += mu * (JtJ(k, k) + 1e-6);
        if (held[size_t(k)]) {
          A.row(k).setZero();
          A.col(k).setZero();
          A(k, k) = 1.0;
          rhs[k] = 0.0;
        }
      }
      const Eigen::VectorXd delta = A.ldlt().solve(rhs);
      thStep = theta + delta;
      for (int k = 0; k < n; ++k) thStep[k] = clampParam(params[size_t(k)], thStep[k]);
      residuals(thStep, rTry);
      const double tryCost = rTry.squaredNorm();
      if (tryCost < cost) {
        const double gain = cost - tryCost;
        theta = thStep;
        r = rTry;
        cost = tryCost;
        mu = std::max(mu * 0.3, 1e-7);
        accepted = true;
        if (gain < 1e-4 * (1.0 + cost) || delta.norm() < 1e-4) done = true;
      } else {
        mu *= 8.0;
      }
    }
    if (!accepted) done = true;  // no step lowers the cost: a minimum within the bounds
  }
  apply(theta, face);
  return cost;
}

FittedFace FapFitter::fit(const Landmarks68& landmarks, const TrackCamera& camera, const FittedFace* start,
                          bool rigidOnly) const {
  const std::vector<glm::vec2> target = observed(landmarks);
  const glm::vec2 leftEye = 0.5f * (landmarks[42] + landmarks[45]), rightEye = 0.5f * (landmarks[36] + landmarks[39]);
  const float iod = std::max(glm::length(leftEye - rightEye), 2.0f);
  FittedFace face = start ? *start : initialFace(target, iod, camera);
  if (rigidOnly || !start)
    for (int n : fittedExpressionFaps()) face.faps[size_t(n - 1)] = 0.0f;
  // The pose from the points no expression moves (eye corners, nose), then
  // the expression with the pose held, then the pose again from every point
  // with the expression held: an expression never stands in for a turn.
  // The upper lids from the eyes' openings against the person's own (a full
  // blink is the lid gap: 1024 IRISD units), under the last pose; the lower lids rest.
  auto lids = [&] {
    face.faps[18] = lidClosure(facingOpening(eyeOpening(landmarks, 42), face), neutralOpening_[0], shutOpening_[0]);
    face.faps[19] = lidClosure(facingOpening(eyeOpening(landmarks, 36), face), neutralOpening_[1], shutOpening_[1]);
    face.faps[20] = face.faps[21] = 0.0f;
  };
  if (!rigidOnly) lids();
  solve(target, iod, camera, face, true, false, Stage::Rigid);
  if (!rigidOnly) {
    lids();
    solve(target, iod, camera, face, false, true, Stage::All);
    solve(target, iod, camera, face, true, false, Stage::Rigid);
    solve(target, iod, camera, face, false, true, Stage::All);
  }
  double all = 0.0, mouth = 0.0;
  int mouthCount = 0;
  const float toIod = 1.0f / iod;
  for (size_t i = 0; i < points_.size(); ++i) {
    const glm::vec2 d = (projectPoint(i, face.faps, face.translation, camera) - target[i]) * toIod;
    const double e = double(glm::dot(d, d));
    if (points_[i].weight > kOutlineWeight) all += e;
    if (points_[i].mouth) {
      mouth += e;
      ++mouthCount;
    }
  }
  size_t counted = 0;
  for (const Point& p : points_) counted += p.weight > kOutlineWeight;
  face.rmsError = float(std::sqrt(all / double(std::max<size_t>(counted, 1))));
  face.mouthError = mouthCount ? float(std::sqrt(mouth / mouthCount)) : 0.0f;
  face.converged = true;
  return face;
}

std::vector<glm::vec3> FapFitter::modelResiduals(const Landmarks68& landmarks, const TrackCamera& camera,
                                                 const FittedFace& face) const {
  const std::vector<glm::vec2> target = observed(landmarks);
  const float au = Fapu::AU;
  glm::mat4 headTurn(1.0f);  // what deformPoint does: pitch, then yaw, then roll
  headTurn = glm::rotate(headTurn, face.faps[49] * au, glm::vec3(0, 0, 1));
  headTurn = glm::rotate(headTurn, face.faps[48] * au, glm::vec3(0, 1, 0));
  headTurn = glm::rotate(headTurn, face.faps[47] * au, glm::vec3(1, 0, 0));
  const glm::mat3 back = glm::transpose(glm::mat3(headTurn));
  std::vector<glm::vec3> out;
  for (size_t i = 0; i < points_.size(); ++i) {
    const glm::vec3 p = deformPoint(points_[i].rest + offsets_[i], points_[i].influences, rig_, face.faps);
    const glm::vec3 c = toCamera(p, face.translation);
    const glm::vec3 ray = glm::normalize(glm::vec3((target[i] - camera.centre) / camera.focalPx, 1.0f));
    const glm::vec3 miss = ray * glm::dot(c, ray) - c;  // camera space
    out.push_back(back * glm::vec3(miss.x, -miss.y, -miss.z));
  }
  return out;
}

}  // namespace facestyler
