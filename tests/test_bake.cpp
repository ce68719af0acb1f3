// The synthetic round trip: a reference head with a known texture is rendered
// orthographically from front, left and right; those renders are the photos;
// the bake must give back the reference's own cylinder map.
#include "bake/baker.h"
#include "bake/cylinder.h"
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

class Bake : public GpuTest {};

TEST_F(Bake, SyntheticRoundTripRecoversTheReferenceMap) {
  const GenericHead head = loadMakeHumanHead();
  const CylinderProjection cylinder = CylinderProjection::fit(head.skin);
  const TriangleMesh textured = withCylinderUvs(head.skin, cylinder);
  const int mapSize = 1024, photoSize = 1024;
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

  std::vector<View> views = {orthographicView("front", {0, 0, 1}, bounds), orthographicView("left", {1, 0, 0}, bounds),
                             orthographicView("right", {-1, 0, 0}, bounds)};
  std::vector<gpu::GpuImage> photos;
  std::vector<BakeView> bakeViews;
  for (const View& v : views) {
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
    saveImage(test::artifactDir() / ("roundtrip_" + v.name + ".png"), photo);
    photos.push_back(gpu::uploadTexture(ctx(), photo));
    bakeViews.push_back({vp, nullptr});
  }
  for (size_t i = 0; i < photos.size(); ++i) bakeViews[i].photo = &photos[i];

  Baker baker(ctx());
  BakeSettings settings;
  settings.size = mapSize;
  const BakeResult result = baker.bake(head.skin, head.skin, cylinder, bakeViews, settings);
  saveImage(test::artifactDir() / "roundtrip_baked.png", result.map);
  saveImage(test::artifactDir() / "roundtrip_reference.png", reference);

  size_t seen = 0;
  for (size_t i = 0; i < result.map.pixels.size(); i += 4) seen += result.map.pixels[i + 3] == 255;
  const double coverage = double(seen) / double(mapSize * mapSize);
  const double db = psnr(result.map, reference, &result.map);
  std::printf("round trip: PSNR %.2f dB over the %.1f%% of texels some view saw\n", db, coverage * 100.0);
  EXPECT_GE(db, 30.0);
  EXPECT_GT(coverage, 0.5);
  // Filled texels exist and hold colour (no holes).
  for (size_t i = 0; i < result.map.pixels.size(); i += 4)
    ASSERT_FALSE(result.map.pixels[i] == 0 && result.map.pixels[i + 1] == 0 && result.map.pixels[i + 2] == 0)
        << "black texel at " << i / 4;
}
