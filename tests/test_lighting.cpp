// Light out and back in, and the fill with no seam (issue: the head from every
// side): the spherical-harmonic light's CPU side, the lighting file's reader,
// and the completion of a cylinder map's unseen texels.
#include "core/error.h"
#include "fill/map_completion.h"
#include "image/colour.h"
#include "lighting/sh.h"
#include "project/lighting_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace facestyler;

namespace {

std::string lightingError(const std::string& text) {
  try {
    parseLighting(text, "l.txt");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Format) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "expected an error for:\n" << text;
  return {};
}

}  // namespace

TEST(ShLight, FlatIsOneAndADirectionalLightIsItsClampedCosine) {
  for (const glm::vec3 n : {glm::vec3(0, 0, 1), glm::vec3(1, 0, 0), glm::normalize(glm::vec3(-1, 2, -3))})
    EXPECT_NEAR(shIrradiance(ShLight::flat(), n).g, 1.0f, 1e-5f);
  // Second-order SH hold max(0, n.d) to within about 0.1 of its peak (Ramamoorthi and Hanrahan).
  const glm::vec3 d = glm::normalize(glm::vec3(0.3f, 0.5f, 1.0f));
  const ShLight l = directionalLight(d, 1.0f, 0.0f);
  for (int i = 0; i < 200; ++i) {
    const float z = 1.0f - 2.0f * (float(i) + 0.5f) / 200.0f, r = std::sqrt(1 - z * z), phi = 2.4f * float(i);
    const glm::vec3 n(r * std::cos(phi), z, r * std::sin(phi));
    EXPECT_NEAR(shIrradiance(l, n).r, std::max(0.0f, glm::dot(n, d)), 0.12f) << n.x << " " << n.y << " " << n.z;
  }
  // The studio light is brighter from its key's side than from behind.
  EXPECT_GT(shIrradiance(studioLight(), d).r, 2.0f * shIrradiance(studioLight(), -d).r);
}

TEST(ShLight, UnknownLightNamesListTheKnownOnes) {
  EXPECT_EQ(lightModeFromName("studio"), LightMode::Studio);
  try {
    lightModeFromName("sunset");
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvalidInput);
    EXPECT_NE(std::string(e.what()).find("'sunset'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("photo, studio, flat"), std::string::npos) << e.what();
  }
}

TEST(LightingFile, RoundTripsAndNamesTheLineOfEveryRejection) {
  LightingFile file;
  ViewLighting front;
  front.view = "front";
  front.delit = true;
  front.samples = 5123;
  front.residual = 0.042f;
  front.light = directionalLight({0.2f, 0.4f, 1.0f}, 0.7f, 0.3f);
  file.views.push_back(front);
  ViewLighting side;
  side.view = "left";
  file.views.push_back(side);
  const LightingFile back = parseLighting(formatLighting(file), "l.txt");
  ASSERT_EQ(back.views.size(), 2u);
  EXPECT_EQ(back.views[0].view, "front");
  EXPECT_TRUE(back.views[0].delit);
  EXPECT_FALSE(back.views[1].delit);
  EXPECT_EQ(back.views[0].samples, 5123u);
  for (size_t k = 0; k < 9; ++k)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(back.views[0].light.c[k][c], front.light.c[k][c], 1e-5f);

  const std::string head = "facestyler-lighting 1\nview front delit samples 10 residual 0.1\n";
  const std::string row = " 1 2 3 4 5 6 7 8 9\n";
  EXPECT_NE(lightingError("").find("l.txt:1: empty lighting file"), std::string::npos);
  EXPECT_NE(lightingError("facestyler-lighting 2\n").find("l.txt:1: unsupported lighting file version"),
            std::string::npos);
  EXPECT_NE(lightingError("lighting 1\n").find("l.txt:1: expected the header"), std::string::npos);
  EXPECT_NE(lightingError(head + "r" + row + "g" + row).find("l.txt:2: view front: the file ends before its 'b' line"),
            std::string::npos);
  EXPECT_NE(lightingError(head + "r 1 2 3\ng" + row + "b" + row).find("l.txt:3: the 'r' line needs 9 numbers, found 3"),
            std::string::npos);
  EXPECT_NE(lightingError(head + "r" + row + "g 1 2 3 4 5 6 7 8 x\nb" + row).find("l.txt:4:"), std::string::npos);
  EXPECT_NE(lightingError(head + "r" + row + "b" + row + "g" + row).find("l.txt:4: expected the 'g' line"),
            std::string::npos);
  EXPECT_NE(lightingError(head + "r 1 2 3 4 5 6 7 8 9 10\n").find("l.txt:3: more than 9 numbers"), std::string::npos);
  EXPECT_NE(
      lightingError("facestyler-lighting 1\nview front maybe samples 1 residual 0\n").find("l.txt:2: expected 'delit'"),
      std::string::npos);
  EXPECT_NE(lightingError(head + "r 1e9 2 3 4 5 6 7 8 9\n").find("out of range"), std::string::npos);
  EXPECT_NE(lightingError("facestyler-lighting 1\n").find("no view"), std::string::npos);
}

namespace {

// A map with a seen face in the middle (a textured, shaded colour) fading out
// over a band, nothing seen elsewhere; texels sure where alpha is 255.
Image8 syntheticMap(int size, float left, float right, uint32_t seed) {
  Image8 m(size, size);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> grain(-12, 12);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float u = (float(x) + 0.5f) / float(size), v = (float(y) + 0.5f) / float(size);
      uint8_t* p = m.at(x, y);
      const float shade = 0.85f + 0.15f * std::sin(6.0f * u + 3.0f * v);
      p[0] = uint8_t(std::clamp(int(210.0f * shade) + grain(rng), 0, 255));
      p[1] = uint8_t(std::clamp(int(160.0f * shade) + grain(rng), 0, 255));
      p[2] = uint8_t(std::clamp(int(130.0f * shade) + grain(rng), 0, 255));
      const float inside = std::min(u - left, right - u) / 0.03f;
      p[3] = uint8_t(std::clamp(inside, 0.0f, 1.0f) * 255.0f * (v > 0.2f && v < 0.8f ? 1.0f : 0.0f));
      if (p[3] == 0) p[0] = p[1] = p[2] = 0;  // what the bake leaves where nothing saw
    }
  return m;
}

glm::vec3 bandMeanLab(const Image8& m, int x0, int x1, int y0, int y1) {
  glm::dvec3 sum(0.0);
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const uint8_t* p = m.at((x + m.width) % m.width, y);
      sum += glm::dvec3(p[0], p[1], p[2]) / 255.0;
      ++n;
    }
  return srgbToLab(glm::vec3(sum / double(n)));
}

}  // namespace

TEST(MapCompletion, MeetsTheSeenTexelsWithoutAStepAndWrapsAround) {
  const int size = 512;
  const Image8 map = syntheticMap(size, 0.35f, 0.65f, 3);
  std::vector<uint8_t> source(size_t(size) * size, 1);
  CompletionOptions o;
  o.prior = glm::vec3(0.3f, 0.2f, 0.15f);  // darker than the face: the membrane must carry the face's colour out
  CompletionStats stats;
  const Image8 done = completeMap(map, source, o, &stats);
  EXPECT_GT(stats.seen, 0.1);
  EXPECT_GT(stats.detailed, 0.5);
  // Seen texels are kept exactly.
  for (int y = size / 4; y < 3 * size / 4; y += 7)
    for (int x = size / 2 - 20; x < size / 2 + 20; ++x)
      for (int c = 0; c < 4; ++c) ASSERT_EQ(done.at(x, y)[c], map.at(x, y)[c]);
  // Across the boundary (at u = 0.65 where the confidence reaches 0): bands of
  // 6 texels each side differ by less than a just-noticeable step or two.
  const int edge = int(0.65f * float(size)) - 16;  // inside the fade: the last sure texels
  for (int y = size / 4; y < 3 * size / 4; y += 32) {
    const float d =
        deltaE2000(bandMeanLab(done, edge - 6, edge, y, y + 16), bandMeanLab(done, edge, edge + 6, y, y + 16));
    EXPECT_LT(d, 2.5f) << "row " << y;
  }
  // The wrap-around: the left and right edges are one line at the back.
  for (int y = 0; y < size; y += 64)
    EXPECT_LT(deltaE2000(bandMeanLab(done, size - 4, size, y, y + 16), bandMeanLab(done, 0, 4, y, y + 16)), 2.0f) << y;
  // Far from the face the fill has texture (detail), not one flat colour.
  double mean = 0, sq = 0;
  int n = 0;
  for (int x = 20; x < 60; ++x)
    for (int y = size / 2; y < size / 2 + 40; ++y) {
      const double g = done.at(x, y)[1];
      mean += g, sq += g * g, ++n;
    }
  mean /= n;
  EXPECT_GT(std::sqrt(sq / n - mean * mean), 1.0) << "the fill is flat";
}

TEST(MapCompletion, TakesTheMirrorWhereOnlyTheOtherSideWasSeen) {
  // Seen on the left half of the face only (a turned head); a green mark on the left cheek.
  const int size = 256;
  Image8 map = syntheticMap(size, 0.3f, 0.5f, 4);
  for (int y = 120; y < 136; ++y)
    for (int x = 90; x < 100; ++x) map.at(x, y)[0] = 60, map.at(x, y)[1] = 200, map.at(x, y)[2] = 60;
  CompletionOptions o;
  o.detail = 0.0f;
  CompletionStats stats;
  const Image8 done = completeMap(map, {}, o, &stats);
  EXPECT_GT(stats.mirrored, 0.02);
  // The right cheek (x -> size - 1 - x) shows the mark, mirrored.
  const uint8_t* mirrored = done.at(size - 1 - 95, 128);
  EXPECT_GT(int(mirrored[1]), int(mirrored[0]) + 60) << int(mirrored[0]) << " " << int(mirrored[1]);
  o.mirror = false;
  const Image8 plain = completeMap(map, {}, o);
  EXPECT_LT(int(plain.at(size - 1 - 95, 128)[1]), int(plain.at(size - 1 - 95, 128)[0]));
}

TEST(MapCompletion, ReflectsTheSeenSideAcrossTheBoundaryOfALargeGap) {
  // Seen on the left (to u = 0.4, sure up to the edge), ending in a dark rim
  // 3 texels wide (a jaw's shadow line, a hairline); a small hole in the seen
  // part (a nostril); nothing seen on the right.
  const int size = 512, edge = int(0.4f * float(size));
  Image8 map(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      uint8_t* p = map.at(x, y);
      const bool rim = x >= edge - 3;
      const bool hole = std::abs(x - 100) < 6 && std::abs(y - 256) < 6;
      const bool seen = x < edge && !hole;
      p[0] = seen ? uint8_t(rim ? 90 : 210) : 0;
      p[1] = seen ? uint8_t(rim ? 60 : 160) : 0;
      p[2] = seen ? uint8_t(rim ? 45 : 130) : 0;
      p[3] = seen ? 255 : 0;
    }
  CompletionOptions o;
  o.detail = 0.0f;
  o.mirror = false;
  o.prior = glm::vec3(0.5f, 0.3f, 0.22f);
  const Image8 reflected = completeMap(map, {}, o);
  o.reflect = 0.0f;
  const Image8 plain = completeMap(map, {}, o);
  for (int y = 64; y < size - 64; y += 16) {
    // Mirrored about the boundary: the rim's three texels, then the face's colour.
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(int(reflected.at(edge + d, y)[0]), 90, 3) << y << " " << d;
    EXPECT_NEAR(int(reflected.at(edge + 3, y)[0]), 210, 3) << y;
    // Bands of 4 texels either side of the boundary agree; without the
    // reflection the fill carries the rim's dark out from the boundary.
    const glm::vec3 seen = bandMeanLab(reflected, edge - 4, edge, y, y + 16);
    EXPECT_LT(deltaE2000(seen, bandMeanLab(reflected, edge, edge + 4, y, y + 16)), 1.0f) << y;
    EXPECT_GT(deltaE2000(seen, bandMeanLab(plain, edge, edge + 4, y, y + 16)), 4.0f) << y;
  }
  // Beyond its reach (a 48th of the width) the fill is the plain fill, and a small hole takes none of it.
  const int far = edge + size / 48 + 2;
  for (int y = 64; y < size - 64; y += 16)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(int(reflected.at(far, y)[c]), int(plain.at(far, y)[c]), 1) << y;
  for (int c = 0; c < 3; ++c) EXPECT_EQ(reflected.at(100, 256)[c], plain.at(100, 256)[c]);
}

TEST(MapCompletion, AGrazingBandThatStraysFromTheSeenSideKeepsLessOfItsPhotograph) {
  // Seen on the left to u = 0.4; then a grazing band 16 texels wide (alpha
  // from 230 down), nothing beyond. In the top half the band holds the skin
  // with its grain (what a grazing view of the cheek shows); in the bottom
  // half it is dark (the photograph's own edge: a shadow line, the background).
  const int size = 512, edge = int(0.4f * float(size));
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> grain(-10, 10);
  Image8 map(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      uint8_t* p = map.at(x, y);
      const int into = x - edge;  // texels into the band
      const bool band = into >= 0 && into < 16, dark = band && y >= size / 2;
      const int g = grain(rng);
      p[0] = x < edge || band ? uint8_t((dark ? 70 : 200) + g) : 0;
      p[1] = x < edge || band ? uint8_t((dark ? 45 : 150) + g) : 0;
      p[2] = x < edge || band ? uint8_t((dark ? 35 : 120) + g) : 0;
      p[3] = x < edge ? 255 : band ? uint8_t(230 - 14 * into) : 0;
    }
  CompletionOptions o;
  o.detail = 0.0f;
  o.mirror = false;
  o.prior = glm::vec3(0.5f, 0.3f, 0.22f);
  const Image8 done = completeMap(map, {}, o);
  o.reflect = 0.0f;  // no reflection: the band keeps its photograph at its alpha
  const Image8 plain = completeMap(map, {}, o);
  auto meanRed = [&](const Image8& m, int y0, int y1) {
    double sum = 0.0;
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = edge; x < edge + 4; ++x) sum += m.at(x, y)[0], ++n;
    return sum / n;
  };
  // The skin band is the photograph's, grain and all.
  EXPECT_NEAR(meanRed(done, 64, 192), meanRed(plain, 64, 192), 3.0);
  EXPECT_NEAR(meanRed(done, 64, 192), 200.0, 6.0);
  // The dark band gives way to the seen side's mirror image, which it did not without the reflection.
  EXPECT_LT(meanRed(plain, 320, 448), 120.0);
  EXPECT_GT(meanRed(done, 320, 448), 180.0);
}

TEST(MapCompletion, RunsOverSmallIslandsOfSeenTexels) {
  // A dark island of sure texels (an ear's rim seen at a grazing angle) far
  // out in the fill: no boundary the fill keeps to. It keeps half its weight
  // and the fill around it is the fill's, not the island's colour; the face
  // (one big seen patch) stays exactly as it was.
  const int size = 512;
  Image8 map = syntheticMap(size, 0.35f, 0.65f, 3);
  for (int y = 250; y < 262; ++y)
    for (int x = 60; x < 66; ++x) {
      uint8_t* p = map.at(x, y);
      p[0] = 40, p[1] = 30, p[2] = 20, p[3] = 255;
    }
  CompletionOptions o;
  o.detail = 0.0f;
  o.mirror = false;
  o.prior = glm::vec3(0.3f, 0.2f, 0.15f);
  // A collar's patch below the jaw: 1/300 of the map, still an island.
  for (int y = 440; y < 470; ++y)
    for (int x = 40; x < 70; ++x) {
      uint8_t* p = map.at(x, y);
      p[0] = 240, p[1] = 240, p[2] = 240, p[3] = 255;
    }
  const Image8 done = completeMap(map, {}, o);
  EXPECT_EQ(done.at(62, 255)[3], 128);
  EXPECT_EQ(done.at(55, 455)[3], 128);
  const int g = done.at(62, 255)[1];
  EXPECT_GT(g, 30 + 20) << "the island kept whole";
  // Four texels beside it: within a few levels of the fill further away.
  EXPECT_NEAR(int(done.at(56, 255)[1]), int(done.at(40, 255)[1]), 6);
  for (int y = size / 4; y < 3 * size / 4; y += 9)
    for (int x = size / 2 - 20; x < size / 2 + 20; ++x) ASSERT_EQ(done.at(x, y)[3], map.at(x, y)[3]);
}

TEST(MapCompletion, UnderACoverTheFillTakesTheCoversColour) {
  // The hair over the scalp: its colour under the shell (the top of the map),
  // the skin's prior elsewhere; the face stays as it was seen.
  const int size = 256;
  const Image8 map = syntheticMap(size, 0.35f, 0.65f, 5);
  CompletionOptions o;
  o.detail = 0.0f;
  o.mirror = false;
  o.prior = glm::vec3(0.45f, 0.25f, 0.18f);
  const Image8 bare = completeMap(map, {}, o);
  o.cover.size = 64;
  o.cover.colour = glm::vec3(0.02f, 0.015f, 0.01f);
  o.cover.weight.assign(64 * 64, 0.0f);
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 64; ++x) o.cover.weight[size_t(y) * 64 + size_t(x)] = 1.0f;
  const Image8 done = completeMap(map, {}, o);
  const int hairG = encodeMapValue(0.015f), skinG = encodeMapValue(0.25f);
  EXPECT_NEAR(int(done.at(20, 10)[1]), hairG, 6) << "under the cover";
  EXPECT_NEAR(int(bare.at(20, 10)[1]), skinG, 12) << "no cover: the prior";
  EXPECT_NEAR(int(done.at(20, 150)[1]), int(bare.at(20, 150)[1]), 3) << "beside the cover";
  for (int y = size / 4; y < 3 * size / 4; y += 9)
    for (int x = size / 2 - 10; x < size / 2 + 10; ++x)
      for (int c = 0; c < 4; ++c) ASSERT_EQ(done.at(x, y)[c], map.at(x, y)[c]);
  // A cover of another size than its weights: none.
  o.cover.size = 63;
  const Image8 ignored = completeMap(map, {}, o);
  EXPECT_EQ(ignored.pixels, bare.pixels);
}

TEST(MapCompletion, RefusesAMaskOfAnotherSize) {
  const Image8 map = syntheticMap(64, 0.4f, 0.6f, 1);
  std::vector<uint8_t> source(10, 1);
  EXPECT_THROW(completeMap(map, source, {}), Error);
}

TEST(Colour, DeltaE2000MatchesSharmasTable) {
  // Pairs 1, 7 and 17 of Sharma, Wu and Dalal (2005), Table 1.
  EXPECT_NEAR(deltaE2000({50.0f, 2.6772f, -79.7751f}, {50.0f, 0.0f, -82.7485f}), 2.0425f, 1e-3f);
  EXPECT_NEAR(deltaE2000({50.0f, 0.0f, 0.0f}, {50.0f, -1.0f, 2.0f}), 2.3669f, 1e-3f);
  EXPECT_NEAR(deltaE2000({50.0f, 2.5f, 0.0f}, {73.0f, 25.0f, -18.0f}), 27.1492f, 1e-3f);
  EXPECT_NEAR(srgbToLab(glm::vec3(1.0f)).x, 100.0f, 0.01f);
}
