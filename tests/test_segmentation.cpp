// Person masks: GrabCut on the real Grace Hopper portrait (flag and sky behind
// her), seeded by the placed head; mask files checked against their photograph.
#include "calibration/calibrate.h"
#include "core/error.h"
#include "image/image_io.h"
#include "landmarks/auto_place.h"
#include "segment/person_colours.h"
#include "segment/person_mask.h"
#include "hair/hair_fit.h"
#include "hair/hair_mesh.h"

#include <algorithm>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

using namespace facestyler;

namespace {
const char* kPhoto = "/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg";

struct Placed {
  Image8 photo;
  FaceLandmarks landmarks;
  AutoPlacement placement;
  CalibratedHead head;
};
const Placed& placed() {
  static const Placed p = [] {
    Placed r;
    r.photo = loadImage8(kPhoto);
    r.landmarks = detectFaceLandmarks(r.photo, kPhoto);
    const GenericHead generic = loadMakeHumanHead();
    r.placement = placeFromLandmarks(generic, r.landmarks, r.photo.width, r.photo.height);
    r.head = calibrate(generic, r.placement.points);
    return r;
  }();
  return p;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an error";
  return {};
}

// The seeds `init` gives the front photograph.
struct FrontSeeds {
  std::vector<glm::vec2> face;
  SegmentationSeeds seeds;
};
FrontSeeds frontSeeds(const Placed& p) {
  FrontSeeds f;
  f.face.assign(p.landmarks.points.begin(), p.landmarks.points.begin() + 27);
  f.seeds.view = makeViewProjection(p.placement.front, p.photo.width, p.photo.height);
  f.seeds.head = &p.head.head.skin;
  f.seeds.face = f.face;
  return f;
}

std::filesystem::path tmp(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "facestyler_segmentation_test";
  std::filesystem::create_directories(dir);
  return dir / name;
}
}  // namespace

TEST(Segmentation, FindsThePersonInFrontOfTheFlagAndTheSky) {
  const Placed& p = placed();
  const FrontSeeds front = frontSeeds(p);
  const SegmentationSeeds& seeds = front.seeds;
  const auto t0 = std::chrono::steady_clock::now();
  const Image8 mask = segmentPerson(p.photo, seeds, kPhoto);
  std::printf("segmentation of %dx%d: %.0f ms\n", p.photo.width, p.photo.height,
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  ASSERT_EQ(mask.width, p.photo.width);
  ASSERT_EQ(mask.height, p.photo.height);
  // Every landmark of the face is the person.
  for (const glm::vec2& l : p.landmarks.points) EXPECT_TRUE(isPerson(mask.at(int(l.x), int(l.y)))) << l.x << "," << l.y;
  // The flag (left), the sky (top right) and the corners are background.
  auto fraction = [&](int x0, int y0, int x1, int y1) {
    size_t on = 0, n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x, ++n) on += isPerson(mask.at(x, y));
    return double(on) / double(n);
  };
  EXPECT_LT(fraction(0, 0, 100, 300), 0.02);      // the flag
  EXPECT_LT(fraction(400, 0, 512, 250), 0.02);    // the sky
  EXPECT_GT(fraction(200, 150, 320, 300), 0.98);  // the face
  // The cap above the forehead is part of the head's outline (hair or hat).
  EXPECT_GT(fraction(220, 40, 300, 80), 0.9);

  // In the bake's photograph: alpha 0 outside, 255 well inside, a band between.
  Image8 photo = p.photo;
  applyPersonMask(photo, mask, 0.02f);
  EXPECT_EQ(photo.at(5, 5)[3], 0);
  EXPECT_EQ(photo.at(260, 220)[3], 255);
  EXPECT_TRUE(hasTransparency(photo));
  EXPECT_FALSE(hasTransparency(p.photo));
  // The person's colours: skin from the cheeks, not the background's blue.
  const PersonColours colours = samplePersonColours(photo, seeds.view, p.head.head);
  ASSERT_TRUE(colours.skin);
  EXPECT_GT(colours.skin->r, colours.skin->b + 0.1f);
  ASSERT_TRUE(colours.hair);
}

TEST(Segmentation, MaskFilesAreCheckedAgainstTheirPhotograph) {
  Image8 mask(64, 48, 0);
  for (size_t i = 3; i < mask.pixels.size(); i += 4) mask.pixels[i] = 255;
  const auto empty = tmp("empty_mask.png");
  savePersonMask(empty, mask);
  EXPECT_NE(errorOf([&] { loadPersonMask(empty, 64, 48); }).find("empty_mask.png: mask is empty"), std::string::npos);
  for (size_t i = 0; i < mask.pixels.size(); i += 4) mask.pixels[i] = mask.pixels[i + 1] = mask.pixels[i + 2] = 255;
  const auto full = tmp("full_mask.png");
  savePersonMask(full, mask);
  EXPECT_NE(errorOf([&] { loadPersonMask(full, 64, 48); }).find("full_mask.png: mask is all foreground"),
            std::string::npos);
  mask.at(0, 0)[0] = 0;
  savePersonMask(full, mask);
  EXPECT_NO_THROW(loadPersonMask(full, 64, 48));
  // Another size of the photograph's shape is scaled (init writes a huge
  // photograph's mask at the size it read); another shape is an error.
  EXPECT_NO_THROW(loadPersonMask(full, 640, 480));
  EXPECT_NO_THROW(loadPersonMask(full, 6400, 4810));  // within a pixel of the mask's
  const std::string size = errorOf([&] { loadPersonMask(full, 640, 400); });
  EXPECT_NE(size.find("full_mask.png: mask is 64x48, its photograph 640x400 (another shape)"), std::string::npos)
      << size;
  EXPECT_NE(errorOf([&] { loadPersonMask(full, 64, 46); }).find("another shape"), std::string::npos);
  EXPECT_NE(errorOf([&] { loadPersonMask(tmp("missing.png"), 64, 48); }).find("missing.png"), std::string::npos);
}

// The hair mesh's outline in the front view follows the person's outline
// (Grace Hopper's cap and hair): within a few pixels where the hemisphere
// was off by many.
TEST(HairFit, HairOutlineMeetsThePersonsOutline) {
  const Placed& p = placed();
  const FrontSeeds front = frontSeeds(p);
  const SegmentationSeeds& seeds = front.seeds;
  const Image8 mask = segmentPerson(p.photo, seeds, kPhoto);
  // The generic skull is wider and taller than her outline: pulled inside it first, as init does.
  FeaturePointSet pulled = p.head.points;
  EXPECT_GT(pullOutlinePointsInside(pulled, p.head.head, seeds.view, mask), 0);
  const CalibratedHead head = calibrate(loadMakeHumanHead(), pulled);
  for (FdpId id : {FdpId{11, 4}, FdpId{10, 1}, FdpId{10, 2}}) {
    const glm::vec2 q =
        seeds.view.textureCoordinate(head.points.at(id)) * glm::vec2(float(p.photo.width), float(p.photo.height));
    EXPECT_TRUE(isPerson(mask.at(int(q.x), int(q.y)))) << toString(id);
  }
  const auto hemisphere = fitHairHemisphere(head.head);
  const HairFit fit = fitHairToSilhouette(hemisphere, head.head, seeds.view, mask);
  ASSERT_GE(fit.directions, 12);
  const glm::vec2 size(float(p.photo.width), float(p.photo.height));
  auto P = [&](int g, int i) { return head.head.point({uint8_t(g), uint8_t(i)}); };
  const glm::vec3 c3(0.5f * (P(10, 1).x + P(10, 2).x), 0.5f * (P(10, 1).y + P(10, 2).y),
                     0.5f * (P(11, 1).z + P(11, 6).z));
  const glm::vec2 c = seeds.view.textureCoordinate(c3) * size;
  auto errors = [&](const std::array<glm::vec3, kHairPointCount>& pts) {
    std::array<glm::vec2, kHairPointCount> proj{};
    for (size_t i = 0; i < kHairPointCount; ++i) proj[i] = seeds.view.textureCoordinate(pts[i]) * size;
    std::vector<float> e;
    for (int k = 3; k <= 33; k += 3) {  // 15 to 165 degrees: above the ears
      const float a = glm::radians(5.0f * float(k));
      const float hair = hairOutlineRadius(proj, c, a), outline = maskOutlineRadius(mask, c, a, 0.5f * hair);
      if (outline > 0.0f) e.push_back(std::abs(hair - outline));
    }
    std::sort(e.begin(), e.end());
    return e.empty() ? 1e9f : e[e.size() / 2];
  };
  const float before = errors(hemisphere), after = errors(fit.points);
  std::printf("hair outline vs the person's: median %.1f px before, %.1f px after\n", before, after);
  EXPECT_LT(after, 4.0f);
  EXPECT_LT(after, before);
  // Hair stays outside the skin.
  for (const glm::vec3& h : fit.points) EXPECT_GT(glm::length(h - c3), 0.05f);
}
