// dlib landmarks on the real Grace Hopper portrait, and the FDPs placed from them.
#include "bake/view_projection.h"
#include "calibration/calibrate.h"
#include "core/error.h"
#include "image/image_io.h"
#include "landmarks/auto_place.h"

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

TEST(Landmarks, NoFaceAndSeveralFacesAreClearErrors) {
  try {
    detectFaceLandmarks(Image8(300, 300, 128), "grey.png");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("grey.png: no face found"), std::string::npos) << e.what();
  }
  Image8 two(photo().width * 2, photo().height);
  for (int y = 0; y < photo().height; ++y)
    for (int x = 0; x < two.width; ++x) std::copy_n(photo().at(x % photo().width, y), 4, two.at(x, y));
  try {
    detectFaceLandmarks(two, "pair.png");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("2 faces found"), std::string::npos) << e.what();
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
