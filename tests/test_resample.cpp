#include "image/resample.h"

#include <gtest/gtest.h>

using namespace facestyler;

TEST(BoxDownsample, AveragesWholeBlocks) {
  ImageF img(4, 2, 0.0f);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 4; ++c) img.at(x, y)[c] = float(x + 4 * y);
  const ImageF out = boxDownsample(img, 2);
  ASSERT_EQ(out.width, 2);
  ASSERT_EQ(out.height, 1);
  EXPECT_FLOAT_EQ(out.at(0, 0)[0], (0 + 1 + 4 + 5) / 4.0f);
  EXPECT_FLOAT_EQ(out.at(1, 0)[0], (2 + 3 + 6 + 7) / 4.0f);
}

TEST(BoxDownsample, NonIntegerRatioPreservesTheMean) {
  ImageF img(10, 7, 0.0f);
  double sum = 0;
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 10; ++x) {
      const float v = float((x * 31 + y * 17) % 23);
      for (int c = 0; c < 4; ++c) img.at(x, y)[c] = v;
      sum += v;
    }
  const ImageF out = boxResize(img, 3, 2);
  double outSum = 0;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) outSum += out.at(x, y)[0];
  EXPECT_NEAR(outSum / 6.0, sum / 70.0, 1e-4);
}

TEST(BoxDownsample, FitsMaxSideAndKeepsAspect) {
  Image8 img(1612, 1368, 128);
  const Image8 out = boxDownsample(img, 1024);
  EXPECT_EQ(out.width, 1024);
  EXPECT_EQ(out.height, 869);  // 1368 * 1024 / 1612 = 868.99
  EXPECT_EQ(out.at(500, 500)[0], 128);  // a flat image stays flat
}

TEST(BoxDownsample, SmallImagesAreUntouched) {
  Image8 img(100, 50, 7);
  const Image8 out = boxDownsample(img, 1024);
  EXPECT_EQ(out.width, 100);
  EXPECT_EQ(out.pixels, img.pixels);
}

TEST(BoxDownsample, EightBitAveragesInLinearLight) {
  Image8 img(2, 1);
  img.at(0, 0)[0] = 0;
  img.at(1, 0)[0] = 255;
  img.at(0, 0)[3] = img.at(1, 0)[3] = 255;
  const Image8 out = boxResize(img, 1, 1);
  // Half the light of white is sRGB 188, not 128.
  EXPECT_NEAR(out.at(0, 0)[0], 188, 1);
  EXPECT_EQ(out.at(0, 0)[3], 255);
}

TEST(Mirror, SwapsLeftAndRight) {
  Image8 img(3, 2);
  for (int x = 0; x < 3; ++x) img.at(x, 1)[0] = uint8_t(10 * x);
  const Image8 m = mirrorHorizontal(img);
  EXPECT_EQ(m.at(0, 1)[0], 20);
  EXPECT_EQ(m.at(2, 1)[0], 0);
  EXPECT_EQ(mirrorHorizontal(m).pixels, img.pixels);
}

TEST(Srgb, RoundTripsEveryValue) {
  for (int v = 0; v < 256; ++v) EXPECT_EQ(linearToSrgb(srgbToLinear(uint8_t(v))), v);
}
