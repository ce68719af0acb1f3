// dlib landmarks on the real Grace Hopper portrait, and the FDPs placed from them.
#include "projection/view_projection.h"
#include "calibration/calibrate.h"
#include "core/error.h"
#include "image/image_io.h"
#include "landmarks/auto_place.h"

#include <cmath>

#include <gtest/gtest.h>

using namespace facestyler;

namespace {
const char* kPhoto = "/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg";
const Image8& photo() {
  static const Image8 p = loadImage8(kPhoto);
  return p;
}
const FaceLandmarks& landmarks() {
  static const FaceLandmarks l = detectFaceLandmarks(photo(), kPhoto);
  return l;
}
}  // namespace

TEST(Landmarks, FindsTheFaceInTheDemoPortrait) {
  const FaceLandmarks& l = landmarks();
  EXPECT_GT(l.box.z - l.box.x, 100.0f);
  for (const glm::vec2& p : l.points) {
    EXPECT_GT(p.x, l.box.x - 40);
    EXPECT_LT(p.x, l.box.z + 40);
  }
  EXPECT_LT(l.points[37].y, l.points[51].y);  // eyes above the mouth
  EXPECT_LT(l.points[36].x, l.points[45].x);  // the person's right eye on the image left
}

TEST(Landmarks, NoFaceIsAClearErrorAndAGroupPhotoPicksAFace) {
  try {
    detectFaceLandmarks(Image8(300, 300, 128), "grey.png");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("grey.png: no face found"), std::string::npos) << e.what();
  }
    // Two faces, the right one larger: it is taken by default; --face picks either.
  Image8 pair(photo().width + photo().width / 2, photo().height, 0);
  for (int y = 0; y < photo().height / 2; ++y)  // the left face at half size
    for (int x = 0; x < photo().width / 2; ++x) std::copy_n(photo().at(2 * x, 2 * y), 4, pair.at(x, y + photo().height / 4));
  for (int y = 0; y < photo().height; ++y)
    for (int x = 0; x < photo().width; ++x) std::copy_n(photo().at(x, y), 4, pair.at(photo().width / 2 + x, y));
  const FaceLandmarks largest = detectFaceLandmarks(pair, "pair.png");
  EXPECT_EQ(largest.faces, 2);
  EXPECT_EQ(largest.face, 2);
  EXPECT_GT(largest.box.x, float(photo().width / 2));
  const FaceLandmarks first = detectFaceLandmarks(pair, "pair.png", 1);
  EXPECT_EQ(first.face, 1);
  EXPECT_LT(first.box.z, float(photo().width / 2));
  try {
    detectFaceLandmarks(pair, "pair.png", 3);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("pair.png: face 3 asked for, but 2 faces were found"), std::string::npos)
        << e.what();
  }
}

TEST(AutoPlace, FeaturePointsProjectOntoTheirLandmarks) {
  const GenericHead generic = loadMakeHumanHead();
  const AutoPlacement placed = placeFromLandmarks(generic, landmarks(), photo().width, photo().height);
  const ViewProjection vp = makeViewProjection(placed.front, photo().width, photo().height);
  for (const LandmarkMapping& m : landmarkToFdp()) {
    glm::vec2 expected(0.0f);
    for (int i : m.landmarks) expected += landmarks().points[size_t(i)];
    expected /= float(m.landmarks.size());
    const glm::vec2 uv = vp.textureCoordinate(*placed.points[m.fdp]);
    EXPECT_LT(glm::length(uv * glm::vec2(photo().width, photo().height) - expected), 0.05f) << toString(m.fdp);
  }
  // Complete, and good enough to calibrate without folding.
  for (const auto& p : placed.points.face) EXPECT_TRUE(p.has_value());
  EXPECT_NO_THROW(calibrate(generic, placed.points));
}

// Landmarks of a head turned 25 degrees, tilted and rolled, seen by a phone at
// 0.6 m: the fit finds the pose and the camera, and the FDPs land on their rays.
TEST(AutoPlace, SolvesTheHeadPoseAndPerspectiveCamera) {
  const GenericHead generic = loadMakeHumanHead();
  const int w = 1200, h = 1600;
  const glm::vec3 centre = 0.5f * (generic.point({10, 1}) + generic.point({10, 2}));
  for (const bool perspective : {false, true}) {
    View truth = viewCenteredOn(centre, {std::sin(glm::radians(25.0f)), std::sin(glm::radians(-8.0f)), 0.9f}, 0.32f);
    truth.imageRotate = 6.0f;
    if (perspective) truth.focalLength = 0.6f / 0.32f;
    const ViewProjection vp = makeViewProjection(truth, w, h);
    FaceLandmarks lm;
    for (const LandmarkMapping& m : landmarkToFdp())
      for (int i : m.landmarks) lm.points[size_t(i)] = vp.textureCoordinate(generic.point(m.fdp)) * glm::vec2(w, h);
    const AutoPlacement placed =
        placeFromLandmarks(generic, lm, w, h, perspective ? truth.focalLength : std::optional<float>{});
    const glm::vec3 want = glm::normalize(truth.cameraPos), got = glm::normalize(placed.front.cameraPos);
    EXPECT_LT(glm::degrees(std::acos(std::min(1.0f, glm::dot(want, got)))), 1.5f) << perspective;
    EXPECT_NEAR(placed.front.imageRotate, truth.imageRotate, 1.0f);
    EXPECT_NEAR(placed.yawPitchRoll.x, glm::degrees(std::atan2(want.x, want.z)), 1.5f);
    // Some landmarks serve two FDPs (3.1 and 3.5 share 43, 44), so the synthetic set is not exactly rigid.
    EXPECT_LT(placed.rmsPixels, 0.01f * float(h));
    EXPECT_EQ(placed.front.focalLength.has_value(), perspective);
    if (perspective) {
      const ViewProjection fitted = makeViewProjection(placed.front, w, h);
      EXPECT_LT(glm::length(fitted.cameraCentre - vp.cameraCentre), 0.02f);  // within 2 cm of the true camera
    }
  }
}

TEST(AutoPlace, AProfileGivenAsFrontIsAClearError) {
  const GenericHead generic = loadMakeHumanHead();
  const View side = viewCenteredOn(generic.point({9, 3}), {1.0f, 0.0f, 0.25f}, 0.32f);  // 76 degrees
  const ViewProjection vp = makeViewProjection(side, 800, 800);
  FaceLandmarks lm;
  for (const LandmarkMapping& m : landmarkToFdp())
    for (int i : m.landmarks) lm.points[size_t(i)] = vp.textureCoordinate(generic.point(m.fdp)) * glm::vec2(800.0f);
  try {
    placeFromLandmarks(generic, lm, 800, 800);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("turned too far for a front photograph"), std::string::npos) << e.what();
  }
}
