#include "calibration/calibrate.h"
#include "calibration/rbf.h"
#include "core/error.h"
#include "mesh/mesh_ops.h"
#include "pipeline/head_builder.h"
#include "project/project.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace facestyler;

namespace {
const GenericHead& generic() {
  static const GenericHead h = loadMakeHumanHead();
  return h;
}

std::string errorOf(const FeaturePointSet& s) {
  try {
    calibrate(generic(), s);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvalidInput);
    return e.what();
  }
  ADD_FAILURE() << "expected an error";
  return {};
}
}  // namespace

TEST(Rbf, InterpolatesExactlyAndReproducesAffineMaps) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> d(-1.0f, 1.0f);
  std::vector<glm::vec3> c(40), t(40);
  for (size_t i = 0; i < c.size(); ++i) {
    c[i] = {d(rng), d(rng), d(rng)};
    t[i] = c[i] + 0.1f * glm::vec3(d(rng), d(rng), d(rng));
  }
  const RbfDeformation f(c, t);
  for (size_t i = 0; i < c.size(); ++i) EXPECT_LT(glm::length(f(c[i]) - t[i]), 1e-5f);
  // Affine targets: the map is that affine map everywhere.
  const glm::mat3 A(1.15f, 0.02f, 0.0f, 0.0f, 0.85f, 0.01f, 0.03f, 0.0f, 1.1f);
  for (size_t i = 0; i < c.size(); ++i) t[i] = A * c[i] + glm::vec3(0.2f, -0.1f, 0.05f);
  const RbfDeformation g(c, t);
  const glm::vec3 probe(0.3f, -0.7f, 0.25f);
  EXPECT_LT(glm::length(g(probe) - (A * probe + glm::vec3(0.2f, -0.1f, 0.05f))), 1e-4f);
}

TEST(Rbf, CoplanarOrDuplicatePointsAreRejected) {
  std::vector<glm::vec3> c = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5f, 0.5f, 0}};
  EXPECT_THROW(RbfDeformation(c, c), Error);
  c = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 1}};
  EXPECT_THROW(RbfDeformation(c, c), Error);
}

TEST(Calibration, GenericPointsLeaveTheHeadUnchanged) {
  const CalibratedHead out = calibrate(generic(), featurePointsOf(generic()));
  float worst = 0.0f;
  for (size_t i = 0; i < generic().skin.vertices.size(); ++i)
    worst = std::max(worst, glm::length(out.head.skin.vertices[i].position - generic().skin.vertices[i].position));
  EXPECT_LT(worst, 1e-5f);
}

TEST(Calibration, FeaturePointsLandOnTheirTargets) {
  std::mt19937 rng(3);
  std::normal_distribution<float> d(0.0f, 0.0007f);  // placement jitter of a careful user
  FeaturePointSet s = featurePointsOf(generic());
  for (size_t i = 0; i < kFaceFdpCount; ++i)
    if (faceFdps()[i].source == FdpSource::Placed) s.face[i] = *s.face[i] + glm::vec3(d(rng), d(rng), d(rng));
  const CalibratedHead out = calibrate(generic(), s);
  const float size = headSize(generic());
  for (size_t i = 0; i < kFaceFdpCount; ++i) {
    if (faceFdps()[i].source != FdpSource::Placed || generic().fdpVertex[i] < 0) continue;
    const glm::vec3 v = out.head.skin.vertices[size_t(generic().fdpVertex[i])].position;
    EXPECT_LT(glm::length(v - *s.face[i]), 1e-4f * size) << toString(faceFdps()[i].id);
  }
  // Derived points (teeth, tongue) were filled in and moved with the face.
  EXPECT_TRUE((out.points[{9, 8}].has_value()));
  EXPECT_EQ(countFlippedTriangles(generic().skin, out.head.skin), 0u);
}

TEST(Calibration, AnisotropicProportionChangeFoldsNothing) {
  const glm::vec3 c = boundsOf(generic().skin).center();
  for (const glm::vec3 scale :
       {glm::vec3(1.15f, 0.85f, 1.0f), glm::vec3(0.85f, 1.15f, 1.15f), glm::vec3(1.0f, 0.85f, 0.85f)}) {
    FeaturePointSet s = featurePointsOf(generic());
    for (auto& p : s.face) p = c + (*p - c) * scale;
    const CalibratedHead out = calibrate(generic(), s);
    EXPECT_EQ(countFlippedTriangles(generic().skin, out.head.skin), 0u);
    const float size = headSize(generic());
    for (size_t i = 0; i < kFaceFdpCount; ++i)
      if (generic().fdpVertex[i] >= 0 && faceFdps()[i].source == FdpSource::Placed)
        EXPECT_LT(glm::length(out.head.skin.vertices[size_t(generic().fdpVertex[i])].position - *s.face[i]),
                  1e-4f * size);
  }
}

TEST(Calibration, EyesMoveRigidly) {
  FeaturePointSet s = featurePointsOf(generic());
  s[{3, 5}] = *s[{3, 5}] + glm::vec3(0.002f, 0.001f, 0.0f);
  const CalibratedHead out = calibrate(generic(), s);
  const auto& a = generic().leftEye.vertices;
  const auto& b = out.head.leftEye.vertices;
  const float d0 = glm::length(a[0].position - a[a.size() / 2].position);
  const float d1 = glm::length(b[0].position - b[b.size() / 2].position);
  EXPECT_NEAR(d1, d0, 1e-6f);
  const glm::vec3 pupil =
      std::max_element(b.begin(), b.end(), [](auto& x, auto& y) { return x.position.z < y.position.z; })->position;
  EXPECT_LT(glm::length(pupil - *s[{3, 5}]), 1e-4f);
}

TEST(Calibration, MissingPointIsNamed) {
  FeaturePointSet s = featurePointsOf(generic());
  s[{9, 3}].reset();
  s[{4, 5}].reset();
  const std::string e = errorOf(s);
  EXPECT_NE(e.find("9.3"), std::string::npos) << e;
  EXPECT_NE(e.find("4.5"), std::string::npos) << e;
}

TEST(Calibration, NanIsRejected) {
  FeaturePointSet s = featurePointsOf(generic());
  s[{2, 1}] = glm::vec3(std::nanf(""), 0.0f, 0.0f);
  EXPECT_NE(errorOf(s).find("2.1"), std::string::npos);
}

TEST(Calibration, DuplicatePointsAreNamed) {
  FeaturePointSet s = featurePointsOf(generic());
  s[{8, 3}] = s[{8, 4}];
  const std::string e = errorOf(s);
  EXPECT_NE(e.find("8.3"), std::string::npos) << e;
  EXPECT_NE(e.find("8.4"), std::string::npos) << e;
}

TEST(Calibration, SwappedEyesAreInconsistent) {
  FeaturePointSet s = featurePointsOf(generic());
  std::swap(s[{3, 5}], s[{3, 6}]);
  EXPECT_NE(errorOf(s).find("inconsistent"), std::string::npos);
}

TEST(Calibration, UpsideDownFaceIsInconsistent) {
  FeaturePointSet s = featurePointsOf(generic());
  for (auto& p : s.face) p->y = -p->y;
  EXPECT_NE(errorOf(s).find("inconsistent"), std::string::npos);
}

TEST(Calibration, WildPointFoldsAndIsRejected) {
  FeaturePointSet s = featurePointsOf(generic());
  s[{5, 1}] = *s[{5, 1}] + glm::vec3(-0.09f, 0.0f, -0.09f);  // cheek pulled through the head
  EXPECT_NE(errorOf(s).find("inconsistent"), std::string::npos);
}

// A refusal read from a file names the file and the line of the point at
// fault: "face.fdp:LINE: feature points ..." (the FDP file's own lines).
TEST(Calibration, RefusalsNameTheFdpFileAndTheLine) {
  FdpFile file;
  file.points = featurePointsOf(generic());
  for (size_t i = 0; i < kFaceFdpCount; ++i)
    if (faceFdps()[i].source != FdpSource::Placed) file.points.face[i].reset();
  const auto lineOf = [](const std::string& text, const std::string& id) {
    int n = 0;
    for (size_t at = 0, next; at < text.size(); at = next + 1) {
      next = text.find('\n', at);
      if (next == std::string::npos) next = text.size();
      ++n;
      if (text.compare(at, id.size() + 1, id + " ") == 0) return n;
    }
    return 0;
  };
  const auto refusal = [&](FdpFile bad) {
    const std::string text = formatFdpFile(bad);
    const FdpFile read = parseFdpFile(text, "face.fdp");
    try {
      calibrate(generic(), read.points);
    } catch (const FeaturePointError& e) {
      return std::pair{std::string(featurePointErrorIn(e, read, "face.fdp").what()), text};
    }
    ADD_FAILURE() << "expected a refusal";
    return std::pair{std::string(), text};
  };
  {  // 11.4 (the top of the head) below the eye
    FdpFile bad = file;
    bad.points[FdpId{11, 4}]->y = bad.points[FdpId{3, 5}]->y - 0.05f;
    const auto [message, text] = refusal(bad);
    EXPECT_EQ(message, "face.fdp:" + std::to_string(lineOf(text, "11.4")) +
                           ": feature points are inconsistent: 11.4 must be above 3.5");
  }
  {  // 2.2 on top of 2.1: the line of the later one
    FdpFile bad = file;
    bad.points[FdpId{2, 2}] = bad.points[FdpId{2, 1}];
    const auto [message, text] = refusal(bad);
    EXPECT_EQ(message, "face.fdp:" + std::to_string(lineOf(text, "2.2")) +
                           ": feature points 2.1 and 2.2 are at the same position");
  }
  {  // missing points have no line: the file alone
    FdpFile bad = file;
    bad.points[FdpId{2, 1}].reset();
    EXPECT_EQ(refusal(bad).first, "face.fdp: feature points missing: 2.1");
  }
}
