// The talking head on the GPU, with validation: FAP streams change the right pixels.
#include "fap/fap_file.h"
#include "golden.h"
#include "image/image_io.h"
#include "pipeline/headless_player.h"
#include "talking_head_fixture.h"

#include "fdp/feature_points.h"

#include <filesystem>

using namespace facestyler;
using facestyler::test::TalkingHeadTest;

namespace {
const std::filesystem::path kXface = std::filesystem::path(FACESTYLER_SHARED_DIR) / "data/fap/xface";
}

TEST_F(TalkingHeadTest, JoyMovesTheMouthAndNotTheBackground) {
  const FapStream joy = readFap(kXface / "joy.fap");
  FapSequencer seq(joy);
  const Image8 neutral = render(seq.values(0));
  const Image8 smile = render(seq.values(60));
  saveImage(test::artifactDir() / "joy_0.png", neutral);
  saveImage(test::artifactDir() / "joy_60.png", smile);
  const glm::vec2 l = project(head().point({8, 3})), r = project(head().point({8, 4}));
  const glm::vec2 t = project(head().point({8, 1})), b = project(head().point({2, 10}));
  const glm::ivec2 lo(int(std::min(l.x, r.x)) - 4, int(t.y) - 4), hi(int(std::max(l.x, r.x)) + 4, int(b.y) + 4);
  const size_t mouth = changedPixels(neutral, smile, lo, hi);
  const size_t area = size_t((hi.x - lo.x) * (hi.y - lo.y));
  EXPECT_GT(mouth, area / 5) << "mouth box " << lo.x << "," << lo.y << " - " << hi.x << "," << hi.y;
  // The background (corners) is untouched.
  EXPECT_EQ(changedPixels(neutral, smile, {0, 0}, {30, 30}, 0), 0u);
  EXPECT_EQ(changedPixels(neutral, smile, {int(kSize) - 30, int(kSize) - 30}, {int(kSize), int(kSize)}, 0), 0u);
}

TEST_F(TalkingHeadTest, BlinkClosesTheEyelidsAndOpensThemAgain) {
  const Image8 open = render(FapValues{});
  FapValues closed{};
  closed[18] = closed[19] = 1024;  // close_t_l_eyelid, close_t_r_eyelid
  const Image8 shut = render(closed);
  const glm::vec2 eye = project(head().leftEyeCenter);
  const glm::ivec2 lo(int(eye.x) - 6, int(eye.y) - 5), hi(int(eye.x) + 6, int(eye.y) + 5);
  EXPECT_GT(changedPixels(open, shut, lo, hi), 20u) << "eyelid did not move over the eye";
  // Nothing else moves: the chin region is identical.
  const glm::vec2 chin = project(head().point({2, 10}));
  EXPECT_EQ(changedPixels(open, shut, glm::ivec2(chin) - 6, glm::ivec2(chin) + 6, 0), 0u);
  const Image8 reopened = render(FapValues{});
  EXPECT_EQ(reopened.pixels, open.pixels);
}

TEST_F(TalkingHeadTest, HeadYawMovesTheHairWithTheHead) {
  auto hairMask = [&](const FapValues& v) {
    scene_->options().hair = true;
    const Image8 with = render(v);
    scene_->options().hair = false;
    const Image8 without = render(v);
    scene_->options().hair = true;
    glm::dvec2 sum(0.0);
    size_t n = 0;
    for (int y = 0; y < int(kSize); ++y)
      for (int x = 0; x < int(kSize); ++x)
        if (std::abs(int(with.at(x, y)[0]) - int(without.at(x, y)[0])) > 8) {
          sum += glm::dvec2(x, y);
          ++n;
        }
    EXPECT_GT(n, 100u) << "no hair visible";
    return glm::vec2(sum / double(std::max<size_t>(n, 1)));
  };
  FapValues yaw{};
  yaw[48] = 35000;  // head_yaw, 0.35 rad to the person's left
  const glm::vec2 hair0 = hairMask(FapValues{}), hair1 = hairMask(yaw);
  // Where the head's crown went: the rotation of 11.4 about 7.1, projected.
  const glm::vec3 pivot = head().point({7, 1});
  const glm::vec3 top = head().point({11, 4}) - pivot;
  const float a = 0.35f;
  const glm::vec3 turned = pivot + glm::vec3(top.x * std::cos(a) + top.z * std::sin(a), top.y,
                                             -top.x * std::sin(a) + top.z * std::cos(a));
  const float crownShift = project(turned).x - project(head().point({11, 4})).x;
  const float hairShift = hair1.x - hair0.x;
  EXPECT_GT(std::abs(hairShift), 2.0f);
  EXPECT_GT(hairShift * crownShift, 0.0f) << "hair moved " << hairShift << " px, the head " << crownShift;
}

TEST_F(TalkingHeadTest, GoldenFramesOfJoy) {
  Image8 env(320, 200);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 320; ++x) {
      uint8_t* p = env.at(x, y);
      p[0] = uint8_t((x / 20) % 2 ? 220 : 60);
      p[1] = uint8_t((y / 20) % 2 ? 200 : 80);
      p[2] = 140;
      p[3] = 255;
    }
  scene_->environment().setImage(env);
  scene_->environment().setBlurRadius(12.0f);
  const FapStream joy = readFap(kXface / "joy.fap");
  FapSequencer seq(joy);
  for (size_t frame : {size_t(30), size_t(60)}) {
    const Image8 img = render(seq.values(frame));
    EXPECT_TRUE(test::matchesGoldenFile(img, "joy_frame_" + std::to_string(frame)));
  }
  // The blur ran once for both frames (cached), and it blurred: neighbouring background pixels are close.
  EXPECT_EQ(scene_->environment().preparedCount(), 1u);
  const Image8 img = render(seq.values(0));
  EXPECT_LT(std::abs(int(img.at(5, 5)[0]) - int(img.at(6, 5)[0])), 8);
}

TEST_F(TalkingHeadTest, EnvironmentCoversWithoutStretching) {
  Image8 tall(100, 400);  // left half red, right half green, a blue band in the middle rows
  for (int y = 0; y < 400; ++y)
    for (int x = 0; x < 100; ++x) {
      uint8_t* p = tall.at(x, y);
      p[0] = x < 50 ? 255 : 0;
      p[1] = x < 50 ? 0 : 255;
      p[2] = (y > 190 && y < 210) ? 255 : 0;
      p[3] = 255;
    }
  scene_->environment().setImage(tall);
  scene_->environment().setBlurRadius(0.0f);
  scene_->camera().zoom = 0.05f;  // the head out of the way
  const Image8 img = render(FapValues{});
  // Square target, tall image: the width fills, the top and bottom are cropped.
  EXPECT_GT(img.at(10, 10)[0], 200);
  EXPECT_GT(img.at(int(kSize) - 10, 10)[1], 200);
  EXPECT_GT(img.at(10, int(kSize) / 2)[2], 200);  // the middle band is in the middle
  EXPECT_LT(img.at(10, 20)[2], 40);               // and thin: only ~5% of the height
}

// An open jaw shows the mouth interior between the lips: the dark-red cavity,
// tongue or teeth, not skin stretched across it nor the background behind.
// (The procedural face map never has red above twice its green.)
TEST_F(TalkingHeadTest, OpenMouthShowsTheMouthInterior) {
  FapValues open{};
  open[2] = 1200;  // open_jaw
  const std::vector<glm::vec3> skin = deformSkin(head(), rig(), open);
  const glm::vec3 upper = head().point({2, 2});
  const glm::vec3 lower = skin[size_t(head().fdpVertex[fdpIndex({2, 3})])];
  ASSERT_GT(upper.y - lower.y, 0.008f) << "the jaw did not open the lips";
  const Image8 frame = render(open);
  saveImage(test::artifactDir() / "open_mouth.png", frame);
  const glm::vec2 c = project(0.5f * (upper + lower));
  size_t interior = 0, checked = 0;
  for (int y = int(c.y) - 2; y <= int(c.y) + 2; ++y)
    for (int x = int(c.x) - 6; x <= int(c.x) + 6; ++x, ++checked) {
      const uint8_t* p = frame.at(x, y);
      const bool darkRed = p[0] > 2 * p[1] && p[0] > p[2] + 10;  // cavity, tongue
      const bool teeth = p[0] > 150 && p[1] > 140 && p[2] > 110 && std::abs(int(p[0]) - int(p[1])) < 30;
      interior += darkRed || teeth;
    }
  EXPECT_GT(interior, checked / 2) << "at " << c.x << "," << c.y;
}
