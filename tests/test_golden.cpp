// Golden-image test: a textured, lit, depth-tested scene rendered offscreen.
#include "golden.h"
#include "gpu/sampler.h"
#include "gpu/upload.h"
#include "gpu_test.h"
#include "image/image_io.h"
#include "gpu/gpu_mesh.h"
#include "render/mesh_pipeline.h"
#include "render/offscreen_target.h"

#include <glm/gtc/matrix_transform.hpp>

using namespace facestyler;
using facestyler::test::GpuTest;

namespace {

Image8 checker(int size, int cells) {
  Image8 img(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const bool on = ((x * cells / size) + (y * cells / size)) % 2 == 0;
      uint8_t* p = img.at(x, y);
      p[0] = on ? 230 : 40;
      p[1] = uint8_t(on ? 200 : 60 + x * 120 / size);
      p[2] = uint8_t(on ? 60 : 90 + y * 140 / size);
      p[3] = 255;
    }
  return img;
}

// Two cubes, the nearer one overlapping the farther: depth testing decides
// the overlap, texturing and lighting show on every face. `cubes`: which to
// draw, in that order (0 the farther, 1 the nearer).
Image8 renderScene(gpu::Context& ctx, std::vector<int> cubes = {0, 1}) {
  OffscreenTarget target(ctx, 256, 192);
  MeshPipeline pipeline(ctx);
  const gpu::GpuMesh cube(ctx, makeCube(1.0f));
  const gpu::GpuImage texture = gpu::uploadTexture(ctx, checker(64, 8));
  const gpu::Sampler sampler = gpu::createLinearSampler(ctx.vkDevice());
  const VkDescriptorSet set = pipeline.textureSet(texture.view(), sampler.get());

  const glm::mat4 proj = glm::perspective(glm::radians(45.0f), 256.0f / 192.0f, 0.1f, 20.0f);
  const glm::mat4 view = glm::lookAt(glm::vec3(0.0f, 0.8f, 4.0f), glm::vec3(0.0f), glm::vec3(0, 1, 0));
  const std::array<glm::mat4, 2> models{
      glm::rotate(glm::translate(glm::mat4(1), glm::vec3(-0.5f, 0.0f, -1.0f)), 0.6f, glm::vec3(0, 1, 0)),
      glm::rotate(glm::rotate(glm::translate(glm::mat4(1), glm::vec3(0.45f, -0.1f, 0.3f)), 0.8f, glm::vec3(0, 1, 0)),
                  0.4f, glm::vec3(1, 0, 0)),
  };
  ctx.immediate([&](VkCommandBuffer cmd) {
    target.begin(cmd, glm::vec4(0.1f, 0.12f, 0.2f, 1.0f));
    pipeline.bind(cmd, set);
    for (const int c : cubes) {
      const glm::mat4& model = models[size_t(c)];
      shader_abi::MeshPush push{};
      push.mvp = proj * view * model;
      const glm::vec3 worldLight = glm::normalize(glm::vec3(0.4f, 0.7f, 0.6f));
      push.lightDir = glm::vec4(glm::transpose(glm::mat3(model)) * worldLight, 0.25f);
      push.tint = glm::vec4(1.0f);
      pipeline.push(cmd, push);
      cube.draw(cmd);
    }
    target.end(cmd);
  });
  return target.readColor(ctx);
}

}  // namespace

class Golden : public GpuTest {};

TEST_F(Golden, TexturedDepthTestedMeshMatchesGolden) {
  const Image8 actual = renderScene(ctx());
  EXPECT_TRUE(test::matchesGoldenFile(actual, "textured_mesh"));
}

TEST_F(Golden, RenderingIsDeterministic) {
  const Image8 a = renderScene(ctx());
  const Image8 b = renderScene(ctx());
  EXPECT_EQ(a.pixels, b.pixels);
}

TEST_F(Golden, ComparisonRejectsADeliberatelyWrongImage) {
  const Image8 actual = renderScene(ctx());
  // Wrong image 1: a 12x12 block (0.29% of pixels) off by 3/255.
  Image8 wrong = actual;
  for (int y = 90; y < 102; ++y)
    for (int x = 120; x < 132; ++x) wrong.at(x, y)[1] = uint8_t(std::min(255, wrong.at(x, y)[1] + 3));
  EXPECT_FALSE(matchesGolden(compareImages(wrong, actual, test::kGoldenTolerance), test::kGoldenFraction));
  // ... while 2/255 everywhere is within tolerance.
  Image8 close = actual;
  for (size_t i = 0; i < close.pixels.size(); ++i)
    if (i % 4 != 3) close.pixels[i] = uint8_t(std::min(255, close.pixels[i] + 2));
  EXPECT_TRUE(matchesGolden(compareImages(close, actual, test::kGoldenTolerance), test::kGoldenFraction));
  // Wrong image 2: the scene mirrored.
  Image8 mirrored = actual;
  for (int y = 0; y < actual.height; ++y)
    for (int x = 0; x < actual.width; ++x) std::copy_n(actual.at(actual.width - 1 - x, y), 4, mirrored.at(x, y));
  // (Compared with the golden file itself: FACESTYLER_UPDATE_GOLDEN=1 must never save this one.)
  const Image8 golden = loadImage8(test::goldenDir() / "textured_mesh.png");
  EXPECT_FALSE(matchesGolden(compareImages(mirrored, golden, test::kGoldenTolerance), test::kGoldenFraction));
}

// The nearer cube drawn first, the farther after it: wherever the nearer one
// covers a pixel, the depth test keeps it (without the test the farther cube
// would overwrite the overlap).
TEST_F(Golden, DepthTestHidesTheFartherCube) {
  const Image8 both = renderScene(ctx(), {1, 0});
  const Image8 nearOnly = renderScene(ctx(), {1});
  const Image8 farOnly = renderScene(ctx(), {0});
  const Image8 empty = renderScene(ctx(), {});
  size_t overlap = 0, nearPixels = 0;
  for (int y = 0; y < both.height; ++y)
    for (int x = 0; x < both.width; ++x) {
      const bool nearHere = !std::equal(nearOnly.at(x, y), nearOnly.at(x, y) + 3, empty.at(x, y));
      const bool farHere = !std::equal(farOnly.at(x, y), farOnly.at(x, y) + 3, empty.at(x, y));
      if (!nearHere) continue;
      ++nearPixels;
      overlap += farHere && !std::equal(farOnly.at(x, y), farOnly.at(x, y) + 3, nearOnly.at(x, y));
      ASSERT_TRUE(std::equal(both.at(x, y), both.at(x, y) + 4, nearOnly.at(x, y))) << "at " << x << "," << y;
    }
  EXPECT_GT(nearPixels, size_t(both.width * both.height / 10));
  EXPECT_GT(overlap, 500u) << "the cubes do not overlap enough to test occlusion";
}
