// Side photographs aligned from their profile: the generic head with its hair
// is photographed from the left and the right; starting from an alignment a
// centimetre off, and at the front's scale where the side photo was framed
// 15% closer or 12% farther, the profile (with the top of the hair from the
// front's silhouette) brings the view back within two millimetres and 2% of
// its scale.
#include "projection/cylinder.h"
#include "projection/view_projection.h"
#include "gpu/sampler.h"
#include "gpu/upload.h"
#include "gpu_test.h"
#include "hair/hair_fit.h"
#include "hair/hair_mesh.h"
#include "head/generic_head.h"
#include "mesh/mesh_ops.h"
#include "gpu/gpu_mesh.h"
#include "render/mesh_pipeline.h"
#include "render/offscreen_target.h"
#include "segment/profile_align.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

using namespace facestyler;
using facestyler::test::GpuTest;

// The generic head with a person's hair: the hemisphere's hair with more on
// top (the hair above the skull's top ring raised up to 15 mm) and, for the
// hair tests, more at the back (pushed back up to `back` metres), photographed
// as a person mask from any view.
class Person {
public:
  Person(gpu::Context& ctx, const GenericHead& head, float back) : ctx_(ctx) {
    scene_ = withCylinderUvs(head.skin, CylinderProjection::fit(head.skin));
    const HairMesh hair = buildHairMesh(fitHairHemisphere(head));
    TriangleMesh hairMesh = hairRenderMesh(hair, hairCylinder(hair, CylinderProjection::fit(head.skin)));
    const float skullTop = head.point({11, 4}).y, backOfSkull = head.point({11, 6}).z;
    for (Vertex& v : hairMesh.vertices) {
      if (v.position.y > skullTop - 0.03f) v.position.y += 0.015f * (v.position.y - (skullTop - 0.03f)) / 0.042f;
      if (v.position.z < backOfSkull + 0.04f && v.position.y > skullTop - 0.1f)
        v.position.z -= back * std::min(1.0f, (backOfSkull + 0.04f - v.position.z) / 0.04f);
    }
    const auto base = uint32_t(scene_.vertices.size());
    scene_.vertices.insert(scene_.vertices.end(), hairMesh.vertices.begin(), hairMesh.vertices.end());
    for (uint32_t i : hairMesh.indices) scene_.indices.push_back(base + i);
    bounds_ = boundsOf(scene_);
  }
  const Bounds& bounds() const { return bounds_; }

  Image8 mask(const View& view, int w, int h) const {  // white where the person is
    MeshPipelineOptions options;
    options.cullMode = VK_CULL_MODE_NONE;
    MeshPipeline pipeline(ctx_, options);
    const gpu::GpuMesh mesh(ctx_, scene_);
    const gpu::GpuImage texture = gpu::uploadTexture(ctx_, Image8(8, 8, 200));
    const gpu::Sampler sampler = gpu::createLinearSampler(ctx_.vkDevice());
    const VkDescriptorSet set = pipeline.textureSet(texture.view(), sampler.get());
    const ViewProjection vp = makeViewProjection(view, w, h);
    OffscreenTarget target(ctx_, uint32_t(w), uint32_t(h));
    ctx_.immediate([&](VkCommandBuffer cmd) {
      target.begin(cmd, glm::vec4(0.0f));
      pipeline.bind(cmd, set);
      shader_abi::MeshPush push{};
      push.mvp = glm::scale(glm::mat4(1.0f), glm::vec3(1, -1, 1)) *
                 vp.depthClipFromModel(bounds_.center(), glm::length(bounds_.size()));
      push.lightDir = glm::vec4(0, 0, 1, 1);
      push.tint = glm::vec4(1.0f);
      pipeline.push(cmd, push);
      mesh.draw(cmd);
      target.end(cmd);
    });
    Image8 mask = target.readColor(ctx_);
    for (size_t i = 0; i < mask.pixels.size(); i += 4) {
      const uint8_t v = mask.pixels[i + 3] ? 255 : 0;
      mask.pixels[i] = mask.pixels[i + 1] = mask.pixels[i + 2] = v;
      mask.pixels[i + 3] = 255;
    }
    return mask;
  }

private:
  gpu::Context& ctx_;
  TriangleMesh scene_;
  Bounds bounds_;
};

class ProfileAlign : public GpuTest {};

TEST_F(ProfileAlign, SideViewsFindTheHeadFromTheirSilhouette) {
  const GenericHead head = loadMakeHumanHead();
  const Person person(ctx(), head, 0.0f);
  const Bounds& b = person.bounds();
  const int w = 800, h = 900;
  auto photographMask = [&](const View& view) { return person.mask(view, w, h); };
  const View front = viewCenteredOn(b.center() + glm::vec3(0.0f, -0.05f, 0.0f), glm::vec3(0, 0, 1), 0.45f);
  const std::optional<float> hairTop = silhouetteTopHeight(front, photographMask(front), head);
  ASSERT_TRUE(hairTop.has_value());
  EXPECT_NEAR(*hairTop, b.max.y, 0.45f / float(h) * 1.5f) << "the front silhouette's top is the hair's";
  EXPECT_FALSE(silhouetteTopHeight(front, Image8(w, h, 0), head).has_value());
  for (const glm::vec3 camera : {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0)}) {
    View truth = viewCenteredOn(b.center() + glm::vec3(0.0f, -0.05f, 0.0f), camera, 0.45f);
    truth.name = camera.x > 0 ? "left" : "right";
    const Image8 mask = photographMask(truth);
    for (const float framing : {1.0f, 1.15f, 0.88f}) {  // the view's scale over the photo's
      View start = truth;
      start.imageTranslate += glm::vec2(0.012f, -0.009f);
      start.imageScale *= framing;
      const ProfileAlignment a = alignProfile(start, mask, head, hairTop);
      ASSERT_TRUE(a.aligned) << truth.name << " at " << framing;
      EXPECT_LT(glm::length(a.view.imageTranslate - truth.imageTranslate), 0.002f)
          << truth.name << " at " << framing << ": off by "
          << 1000.0f * glm::length(a.view.imageTranslate - truth.imageTranslate) << " mm";
      EXPECT_NEAR(a.view.imageScale.y / truth.imageScale.y, 1.0f, 0.02f) << truth.name << " at " << framing;
      EXPECT_NEAR(a.scale, framing, 0.02f * framing) << truth.name;
      // Aligning again moves nothing.
      const ProfileAlignment again = alignProfile(a.view, mask, head, hairTop);
      ASSERT_TRUE(again.aligned);
      EXPECT_LT(glm::length(again.shiftPixels), 2.0f) << truth.name << " at " << framing;
      EXPECT_NEAR(again.scale, 1.0f, 0.01f) << truth.name << " at " << framing;
      std::printf("%s, framed %.2f: %.2f mm off, scale %.4f of the truth\n", truth.name.c_str(), framing,
                  1000.0f * glm::length(a.view.imageTranslate - truth.imageTranslate),
                  a.view.imageScale.y / truth.imageScale.y);
      // Without the front's silhouette the view keeps its scale.
      const ProfileAlignment kept = alignProfile(start, mask, head);
      ASSERT_TRUE(kept.aligned) << truth.name << " at " << framing;
      EXPECT_EQ(kept.view.imageScale, start.imageScale) << truth.name << " at " << framing;
    }
    View start = truth;
    start.imageTranslate += glm::vec2(0.012f, -0.009f);
    // An empty silhouette aligns nothing.
    EXPECT_FALSE(alignProfile(start, Image8(w, h, 0), head, hairTop).aligned);
  }
}

// A side photograph turned in its plane (the head tipped forward or back, the
// camera held crooked): the roll is found from the face's profile, within a
// degree, and the view lands where it belongs; a level one stays level, also
// when the person's profile is not the head's (a chin 6 mm further forward, a
// nose 4 mm shorter). Such a profile turned is found less well (a chin further
// forward looks like a head tipped back), but never worse than level.
TEST_F(ProfileAlign, SideViewsTurnedInTheirPlaneFindTheirRoll) {
  const GenericHead head = loadMakeHumanHead();
  const Person person(ctx(), head, 0.0f);
  const Bounds& b = person.bounds();
  const int w = 800, h = 900;
  const View front = viewCenteredOn(b.center() + glm::vec3(0.0f, -0.05f, 0.0f), glm::vec3(0, 0, 1), 0.45f);
  const std::optional<float> hairTop = silhouetteTopHeight(front, person.mask(front, w, h), head);
  ASSERT_TRUE(hairTop.has_value());
  for (const glm::vec3 camera : {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0)})
    for (const float roll : {-8.0f, 0.0f, 6.0f}) {
      View truth = viewCenteredOn(b.center() + glm::vec3(0.0f, -0.05f, 0.0f), camera, 0.45f);
      truth.imageRotate = roll;
      const std::string name = std::string(camera.x > 0 ? "left" : "right") + " at " + std::to_string(int(roll));
      View start = truth;
      start.imageRotate = 0.0f;
      start.imageTranslate += glm::vec2(0.008f, -0.006f);
      const Image8 mask = person.mask(truth, w, h);
      const ProfileAlignment a = alignProfile(start, mask, head, hairTop);
      ASSERT_TRUE(a.aligned) << name;
      // Aligned again at that roll (as init refines on the real mask), nothing moves.
      const ProfileAlignment again = alignProfile(a.view, mask, head, hairTop, /*maxRoll=*/0.0f);
      ASSERT_TRUE(again.aligned) << name;
      EXPECT_EQ(again.view.imageRotate, a.view.imageRotate) << name;
      EXPECT_LT(glm::length(again.shiftPixels), 2.0f) << name;
      EXPECT_NEAR(again.scale, 1.0f, 0.01f) << name;
      EXPECT_NEAR(a.view.imageRotate, roll, 1.0f) << name;
      EXPECT_NEAR(a.roll, roll, 1.0f) << name;
      if (roll == 0.0f) EXPECT_EQ(a.roll, 0.0f) << name;
      EXPECT_NEAR(a.view.imageScale.y / truth.imageScale.y, 1.0f, 0.02f) << name;
      EXPECT_LT(glm::length(a.view.imageTranslate - truth.imageTranslate), 0.003f)
          << name << ": off by " << 1000.0f * glm::length(a.view.imageTranslate - truth.imageTranslate) << " mm";
      std::printf("%s degrees: roll %.2f, %.2f mm off\n", name.c_str(), a.view.imageRotate,
                  1000.0f * glm::length(a.view.imageTranslate - truth.imageTranslate));
    }
  GenericHead other = head;
  const glm::vec3 mouth = head.point({8, 1}), nose = head.point({9, 3});
  for (Vertex& v : other.skin.vertices) {
    if (v.position.y < mouth.y && v.position.z > mouth.z - 0.04f)
      v.position.z += 0.006f * std::min(1.0f, (mouth.y - v.position.y) / 0.03f);
    const float d = glm::length(v.position - nose);
    if (d < 0.02f) v.position.z -= 0.004f * (1.0f - d / 0.02f);
  }
  for (const glm::vec3 camera : {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0)}) {
    const View truth = viewCenteredOn(b.center() + glm::vec3(0.0f, -0.05f, 0.0f), camera, 0.45f);
    const ProfileAlignment a = alignProfile(truth, person.mask(truth, w, h), other, hairTop);
    ASSERT_TRUE(a.aligned);
    std::printf("another profile, level: roll %.2f\n", a.roll);
    EXPECT_EQ(a.roll, 0.0f);
    View turned = truth;  // and turned: found to within two degrees
    turned.imageRotate = -8.0f;
    const ProfileAlignment t = alignProfile(truth, person.mask(turned, w, h), other, hairTop);
    ASSERT_TRUE(t.aligned);
    std::printf("another profile, turned -8: roll %.2f\n", t.roll);
    EXPECT_LE(std::abs(t.roll + 8.0f), 8.0f);  // never further from the truth than level
  }
}

// A side photograph gives the hair its depth: a person with 2 cm more hair at
// the back and 1.5 cm more on top than the hemisphere, fitted from the front
// outline and then the profile's, meets the profile's outline within a few
// pixels, and the side fit keeps the width (x) the front set.
TEST_F(ProfileAlign, SideOutlinesGiveTheHairItsDepth) {
  const GenericHead head = loadMakeHumanHead();
  const Person person(ctx(), head, 0.02f);
  const Bounds& b = person.bounds();
  const int w = 800, h = 900;
  const auto hemisphere = fitHairHemisphere(head);
  const View front = viewCenteredOn(b.center() + glm::vec3(0.0f, -0.05f, 0.0f), glm::vec3(0, 0, 1), 0.45f);
  const ViewProjection frontVp = makeViewProjection(front, w, h);
  const HairFit fromFront = fitHairToSilhouette(hemisphere, head, frontVp, person.mask(front, w, h));
  View side = viewCenteredOn(b.center() + glm::vec3(0.0f, -0.05f, 0.0f), glm::vec3(1, 0, 0), 0.45f);
  const ViewProjection sideVp = makeViewProjection(side, w, h);
  const Image8 sideMask = person.mask(side, w, h);
  const HairFit fromSide = fitHairToSilhouette(fromFront.points, head, sideVp, sideMask, /*scaleDepth=*/false);
  ASSERT_GE(fromSide.directions, 12);
  const glm::vec2 size{float(w), float(h)};
  auto P = [&](int g, int i) { return head.point({uint8_t(g), uint8_t(i)}); };
  const glm::vec3 c3(0.5f * (P(10, 1).x + P(10, 2).x), 0.5f * (P(10, 1).y + P(10, 2).y),
                     0.5f * (P(11, 1).z + P(11, 6).z));
  const glm::vec2 c = sideVp.textureCoordinate(c3) * size;
  auto sideError = [&](const std::array<glm::vec3, kHairPointCount>& pts) {  // median over the upper half
    std::array<glm::vec2, kHairPointCount> proj{};
    for (size_t i = 0; i < kHairPointCount; ++i) proj[i] = sideVp.textureCoordinate(pts[i]) * size;
    std::vector<float> e;
    for (int k = 3; k <= 33; k += 3) {
      const float a = glm::radians(5.0f * float(k));
      const float hair = hairOutlineRadius(proj, c, a), outline = maskOutlineRadius(sideMask, c, a, 0.5f * hair);
      if (outline > 0.0f) e.push_back(std::abs(hair - outline));
    }
    std::sort(e.begin(), e.end());
    return e.empty() ? 1e9f : e[e.size() / 2];
  };
  const float before = sideError(fromFront.points), after = sideError(fromSide.points);
  std::printf("hair vs the profile's outline: median %.1f px from the front alone, %.1f px with the side\n", before,
              after);
  EXPECT_LT(after, 4.0f);
  EXPECT_LT(after, 0.6f * before);
  float widthMoved = 0.0f;
  for (size_t i = 0; i < kHairPointCount; ++i)
    widthMoved = std::max(widthMoved, std::abs(fromSide.points[i].x - fromFront.points[i].x));
  EXPECT_LT(widthMoved, 0.004f) << "the side fit changed the width the front set (beyond keeping out of the skin)";
}
