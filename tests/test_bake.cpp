// The synthetic round trip: a reference head with a known texture is rendered
// orthographically from front, left and right; those renders are the photos;
// the bake must give back the reference's own cylinder map.
#include "bake/baker.h"
#include "bake/cylinder.h"
#include "core/error.h"
#include "gpu/sampler.h"
#include "gpu/upload.h"
#include "gpu_test.h"
#include "head/generic_head.h"
#include "image/compare.h"
#include "image/image_io.h"
#include "mesh/mesh_ops.h"

#include <glm/gtc/matrix_transform.hpp>
#include "render/gpu_mesh.h"
#include "render/mesh_pipeline.h"
#include "render/offscreen_target.h"

#include <cmath>
#include <numbers>

using namespace facestyler;
using facestyler::test::GpuTest;

namespace {

// Band-limited but busy: several sinusoids per channel, wavelengths 16-40 texels at 1024.
Image8 referenceTexture(int size) {
  Image8 img(size, size);
  const float tau = 2.0f * std::numbers::pi_v<float>;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float u = float(x) / float(size), v = float(y) / float(size);
      uint8_t* p = img.at(x, y);
      p[0] = uint8_t(127.5f + 100.0f * std::sin(tau * (40.0f * u + 7.0f * v)));
      p[1] = uint8_t(127.5f + 100.0f * std::sin(tau * (9.0f * u - 30.0f * v) + 1.0f));
      p[2] = uint8_t(127.5f + 60.0f * std::sin(tau * 25.0f * (u + v)) + 40.0f * std::cos(tau * 64.0f * u));
      p[3] = 255;
    }
  return img;
}

View orthographicView(const std::string& name, glm::vec3 cameraPos, const Bounds& b) {
  View v = viewCenteredOn(b.center(), cameraPos, std::max(b.size().x, std::max(b.size().y, b.size().z)) * 1.1f);
  v.name = name;
  v.fdp = "reference.fdp";
  v.image = name + ".png";
  return v;
}

}  // namespace

class Bake : public GpuTest {
protected:
  struct RoundTrip {
    BakeResult result;
    double psnr = 0.0, coverage = 0.0;
  };

  // Renders the reference head from `cameras` (orthographic, unlit), bakes
  // those renders back, compares the map with the reference over the seen texels.
  RoundTrip roundTrip(const std::vector<std::pair<std::string, glm::vec3>>& cameras, int photoSize,
                      const std::string& tag) {
    const GenericHead head = loadMakeHumanHead();
    const CylinderProjection cylinder = CylinderProjection::fit(head.skin);
    const TriangleMesh textured = withCylinderUvs(head.skin, cylinder);
    const int mapSize = 1024;
    const Image8 reference = referenceTexture(mapSize);

    // Render the reference head: unlit, texture repeats across the seam.
    MeshPipelineOptions options;
    options.cullMode = VK_CULL_MODE_NONE;
    MeshPipeline pipeline(ctx(), options);
    const GpuMesh mesh(ctx(), textured);
    const gpu::GpuImage texture = gpu::uploadTexture(ctx(), reference);
    const gpu::Sampler repeat = gpu::createLinearSampler(ctx().vkDevice(), VK_SAMPLER_ADDRESS_MODE_REPEAT);
    const VkDescriptorSet set = pipeline.textureSet(texture.view(), repeat.get());
    const Bounds bounds = boundsOf(head.skin);

    std::vector<gpu::GpuImage> photos;
    std::vector<BakeView> bakeViews;
    photos.reserve(cameras.size());
    for (const auto& [name, position] : cameras) {
      const View v = orthographicView(name, position, bounds);
      const ViewProjection vp = makeViewProjection(v, photoSize, photoSize);
      OffscreenTarget target(ctx(), photoSize, photoSize);
      ctx().immediate([&](VkCommandBuffer cmd) {
        target.begin(cmd, glm::vec4(0.0f));
        pipeline.bind(cmd, set);
        shader_abi::MeshPush push{};
        const glm::mat4 flipY = glm::scale(glm::mat4(1.0f), glm::vec3(1, -1, 1));  // target's viewport is y-up
        push.mvp = flipY * vp.depthClipFromModel(bounds.center(), glm::length(bounds.size()));
        push.lightDir = glm::vec4(0, 0, 1, 1.0f);  // ambient 1: unlit
        push.tint = glm::vec4(1.0f);
        pipeline.push(cmd, push);
        mesh.draw(cmd);
        target.end(cmd);
      });
      const Image8 photo = target.readColor(ctx());
      if (cameras.size() <= 3) saveImage(test::artifactDir() / ("roundtrip_" + v.name + ".png"), photo);
      photos.push_back(uploadBakePhoto(ctx(), photo));
      bakeViews.push_back({vp, &photos.back()});
    }

    Baker baker(ctx());
    BakeSettings settings;
    settings.size = mapSize;
    RoundTrip r;
    r.result = baker.bake(head.skin, head.skin, cylinder, bakeViews, settings);
    saveImage(test::artifactDir() / ("roundtrip_" + tag + "_baked.png"), r.result.map);
    saveImage(test::artifactDir() / "roundtrip_reference.png", reference);

    size_t seen = 0;
    for (size_t i = 0; i < r.result.map.pixels.size(); i += 4) seen += r.result.map.pixels[i + 3] == 255;
    r.coverage = double(seen) / double(mapSize * mapSize);
    r.psnr = psnr(r.result.map, reference, &r.result.map);
    std::printf("round trip (%s): PSNR %.2f dB over the %.1f%% of texels some view saw\n", tag.c_str(), r.psnr,
                r.coverage * 100.0);
    // Filled texels exist and hold colour (no holes).
    for (size_t i = 0; i < r.result.map.pixels.size(); i += 4)
      EXPECT_FALSE(r.result.map.pixels[i] == 0 && r.result.map.pixels[i + 1] == 0 && r.result.map.pixels[i + 2] == 0)
          << "black texel at " << i / 4;
    return r;
  }
};

TEST_F(Bake, SyntheticRoundTripRecoversTheReferenceMap) {
  const RoundTrip r = roundTrip({{"front", {0, 0, 1}}, {"left", {1, 0, 0}}, {"right", {-1, 0, 0}}}, 1024, "3 views");
  EXPECT_GE(r.psnr, 30.0);
  EXPECT_GT(r.coverage, 0.5);
  EXPECT_EQ(r.result.accumulationPasses, 0u);  // three views: one pass, each triangle with the views that see it
}

// Eighteen views in a ring: every point faces nine of them, more than one
// pass takes, so the map is accumulated over three passes and resolved.
TEST_F(Bake, ManyViewsAccumulateOverSeveralPasses) {
  std::vector<std::pair<std::string, glm::vec3>> cameras;
  for (int i = 0; i < 18; ++i) {
    const float a = float(i) * 20.0f * std::numbers::pi_v<float> / 180.0f;
    cameras.push_back({"ring" + std::to_string(i), {std::sin(a), 0.0f, std::cos(a)}});
  }
  const RoundTrip r = roundTrip(cameras, 512, "18 views");
  EXPECT_EQ(r.result.accumulationPasses, 3u);
  EXPECT_GE(r.psnr, 30.0);
  EXPECT_GT(r.coverage, 0.8);  // the ring sees all around the head
}

// The bake decodes the photographs itself: an sRGB-format image (which the
// sampler would decode a second time) is refused, not silently darkened.
TEST_F(Bake, RefusesPhotographsInAnotherFormat) {
  const GenericHead head = loadMakeHumanHead();
  const CylinderProjection cylinder = CylinderProjection::fit(head.skin);
  const Image8 photo(64, 64);
  const gpu::GpuImage srgb = gpu::uploadTexture(ctx(), photo);  // R8G8B8A8_SRGB
  const View v = orthographicView("front", {0, 0, 1}, boundsOf(head.skin));
  const std::vector<BakeView> views = {{makeViewProjection(v, 64, 64), &srgb}};
  Baker baker(ctx());
  EXPECT_THROW(baker.bake(head.skin, head.skin, cylinder, views, BakeSettings{}), Error);
}
