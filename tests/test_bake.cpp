// The synthetic round trip: a reference head with a known texture is rendered
// orthographically from front, left and right; those renders are the photos;
// the bake must give back the reference's own cylinder map.
#include "bake/baker.h"
#include "projection/cylinder.h"
#include "core/error.h"
#include "gpu/sampler.h"
#include "gpu/upload.h"
#include "gpu_test.h"
#include "head/generic_head.h"
#include "image/internal/compare.h"
#include "image/image_io.h"
#include "mesh/mesh_ops.h"

#include <glm/gtc/matrix_transform.hpp>
#include "gpu/gpu_mesh.h"
#include "render/mesh_pipeline.h"
#include "render/offscreen_target.h"
#include "segment/person_mask.h"

#include <cmath>
#include <numbers>

using namespace facestyler;
using facestyler::test::GpuTest;

namespace {

// Band-limited but busy: several sinusoids per channel, wavelengths 16-40 texels at 1024.
// With `greenFloor`, green never drops below 140: a texel that took a share of
// a green-free background shows it, whatever the texture was there.
Image8 referenceTexture(int size, bool greenFloor = false) {
  Image8 img(size, size);
  const float tau = 2.0f * std::numbers::pi_v<float>;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float u = float(x) / float(size), v = float(y) / float(size);
      uint8_t* p = img.at(x, y);
      p[0] = uint8_t(127.5f + 100.0f * std::sin(tau * (40.0f * u + 7.0f * v)));
      p[1] = greenFloor ? uint8_t(190.0f + 50.0f * std::sin(tau * (9.0f * u - 30.0f * v) + 1.0f))
                        : uint8_t(127.5f + 100.0f * std::sin(tau * (9.0f * u - 30.0f * v) + 1.0f));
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

// How the photographs are taken.
struct Conditions {
  float distance = 0.0f;    // perspective camera this far from the head (metres); 0 = orthographic
  bool background = false;  // a textured magenta/red background behind the head (no green in it)
  bool mask = false;        // the photographs come with person masks (their silhouettes)
  float widen = 1.0f;       // the head baked onto is this much wider than the person photographed
};

// Background pattern: green-free, so a texel that took some of it loses green.
void paintBackground(Image8& photo) {
  for (int y = 0; y < photo.height; ++y)
    for (int x = 0; x < photo.width; ++x) {
      uint8_t* p = photo.at(x, y);
      if (p[3] != 0) continue;
      const bool check = ((x / 24) + (y / 24)) % 2 == 0;
      p[0] = check ? 255 : 200;
      p[1] = 0;
      p[2] = check ? 255 : uint8_t(40 + (x * 7 + y * 3) % 60);
      p[3] = 255;
    }
}

// Seen texels below the green-floored texture's green: the background leaked
// in (a quarter of the texel's colour, or more).
double leakedFraction(const Image8& map) {
  size_t seen = 0, leaked = 0;
  for (size_t i = 0; i < map.pixels.size(); i += 4) {
    if (map.pixels[i + 3] != 255) continue;
    ++seen;
    leaked += map.pixels[i + 1] < 120;
  }
  return seen ? double(leaked) / double(seen) : 0.0;
}

}  // namespace

class Bake : public GpuTest {
protected:
  struct RoundTrip {
    BakeResult result;
    double psnr = 0.0, coverage = 0.0, leaked = 0.0;
  };

  // Renders the reference head from `cameras` (orthographic, unlit), bakes
  // those renders back, compares the map with the reference over the seen texels.
  RoundTrip roundTrip(const std::vector<std::pair<std::string, glm::vec3>>& cameras, int photoSize,
                      const std::string& tag, const Conditions& conditions = {}) {
    const GenericHead head = loadMakeHumanHead();
    const CylinderProjection cylinder = CylinderProjection::fit(head.skin);
    const TriangleMesh textured = withCylinderUvs(head.skin, cylinder);
    const int mapSize = 1024;
    const Image8 reference = referenceTexture(mapSize, conditions.background);

    // Render the reference head: unlit, texture repeats across the seam.
    MeshPipelineOptions options;
    options.cullMode = VK_CULL_MODE_NONE;
    MeshPipeline pipeline(ctx(), options);
    const gpu::GpuMesh mesh(ctx(), textured);
    const gpu::GpuImage texture = gpu::uploadTexture(ctx(), reference);
    const gpu::Sampler repeat = gpu::createLinearSampler(ctx().vkDevice(), VK_SAMPLER_ADDRESS_MODE_REPEAT);
    const VkDescriptorSet set = pipeline.textureSet(texture.view(), repeat.get());
    const Bounds bounds = boundsOf(head.skin);

    std::vector<gpu::GpuImage> photos;
    std::vector<BakeView> bakeViews;
    photos.reserve(cameras.size());
    for (const auto& [name, position] : cameras) {
      View v = orthographicView(name, position, bounds);
      if (conditions.distance > 0.0f) {
        // The pinhole `distance` from the head's centre: D is measured from the image plane through the origin.
        const float D = conditions.distance + glm::dot(bounds.center(), glm::normalize(position));
        v.focalLength = D / v.imageScale.y;
      }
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
      Image8 photo = target.readColor(ctx());
      Image8 silhouette = photo;  // what a segmentation would give: the head's pixels
      for (size_t i = 0; i < silhouette.pixels.size(); i += 4) {
        const uint8_t v8 = photo.pixels[i + 3] != 0 ? 255 : 0;
        silhouette.pixels[i] = silhouette.pixels[i + 1] = silhouette.pixels[i + 2] = v8;
        silhouette.pixels[i + 3] = 255;
      }
      // Photographs are opaque: the render's alpha is not a mask.
      if (conditions.background) paintBackground(photo);
      for (size_t i = 3; i < photo.pixels.size(); i += 4) photo.pixels[i] = 255;
      if (conditions.mask) applyPersonMask(photo, silhouette);
      if (cameras.size() <= 3) saveImage(test::artifactDir() / ("roundtrip_" + tag + "_" + v.name + ".png"), photo);
      photos.push_back(uploadBakePhoto(ctx(), photo));
      bakeViews.push_back({vp, &photos.back(), conditions.mask});
    }

    Baker baker(ctx());
    BakeSettings settings;
    settings.size = mapSize;
    RoundTrip r;
    TriangleMesh surface = head.skin;  // a generic head that differs from the person: wider, as a real one is
    for (Vertex& vx : surface.vertices) {
      const glm::vec3 c = bounds.center();
      vx.position = c + (vx.position - c) * glm::vec3(conditions.widen, 1.0f, conditions.widen);
    }
    r.result = baker.bake(surface, surface, cylinder, bakeViews, settings);
    saveImage(test::artifactDir() / ("roundtrip_" + tag + "_baked.png"), r.result.map);
    saveImage(test::artifactDir() / "roundtrip_reference.png", reference);

    size_t seen = 0;
    for (size_t i = 0; i < r.result.map.pixels.size(); i += 4) seen += r.result.map.pixels[i + 3] == 255;
    r.coverage = double(seen) / double(mapSize * mapSize);
    r.psnr = psnr(r.result.map, reference, &r.result.map);
    r.leaked = conditions.background ? leakedFraction(r.result.map) : 0.0;
    std::printf("round trip (%s): PSNR %.2f dB over the %.1f%% of texels some view saw, %.3f%% of them background\n",
                tag.c_str(), r.psnr, r.coverage * 100.0, r.leaked * 100.0);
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

const std::vector<std::pair<std::string, glm::vec3>> kThreeViews = {
    {"front", {0, 0, 1}}, {"left", {1, 0, 0}}, {"right", {-1, 0, 0}}};

// A phone at arm's length: perspective photographs, baked with their focal length.
TEST_F(Bake, PerspectivePhotographsAtHalfAMetreRoundTrip) {
  Conditions c;
  c.distance = 0.5f;
  const RoundTrip r = roundTrip(kThreeViews, 1024, "perspective 0.5 m", c);
  EXPECT_GE(r.psnr, 31.0);
  EXPECT_GT(r.coverage, 0.45);
}

// Over a coloured, textured background: unmasked, the background reaches the
// map at the silhouettes; with the person masks it does not.
TEST_F(Bake, MasksKeepTheBackgroundOutOfTheMap) {
  Conditions c;
  c.background = true;
  c.widen = 1.04f;
  const RoundTrip unmasked = roundTrip(kThreeViews, 1024, "background, no mask", c);
  c.mask = true;
  const RoundTrip masked = roundTrip(kThreeViews, 1024, "background, masked", c);
  EXPECT_GT(unmasked.leaked, 0.0005) << "the test's leak measure must see an unmasked bake's background";
  EXPECT_LE(masked.leaked, 0.2 * unmasked.leaked);
  EXPECT_GT(masked.coverage, 0.4);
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
