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
#include "hair/hair_mesh.h"
#include "head/generic_head.h"
#include "mesh/mesh_ops.h"
#include "gpu/gpu_mesh.h"
#include "render/mesh_pipeline.h"
#include "render/offscreen_target.h"
#include "segment/profile_align.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>

using namespace facestyler;
using facestyler::test::GpuTest;

class ProfileAlign : public GpuTest {};

TEST_F(ProfileAlign, SideViewsFindTheHeadFromTheirSilhouette) {
  const GenericHead head = loadMakeHumanHead();
  TriangleMesh scene = withCylinderUvs(head.skin, CylinderProjection::fit(head.skin));
  const HairMesh hair = buildHairMesh(fitHairHemisphere(head));
  TriangleMesh hairMesh = hairRenderMesh(hair, hairCylinder(hair, CylinderProjection::fit(head.skin)));
  // A person with more hair on top than the generic head's 12 mm: the hair
  // above the skull's top ring raised 15 mm, so only the front's silhouette
  // says where its top is.
  const float skullTop = head.point({11, 4}).y;
  for (Vertex& v : hairMesh.vertices)
    if (v.position.y > skullTop - 0.03f) v.position.y += 0.015f * (v.position.y - (skullTop - 0.03f)) / 0.042f;
  const auto base = uint32_t(scene.vertices.size());
  scene.vertices.insert(scene.vertices.end(), hairMesh.vertices.begin(), hairMesh.vertices.end());
  for (uint32_t i : hairMesh.indices) scene.indices.push_back(base + i);
  const Bounds b = boundsOf(scene);
  MeshPipelineOptions options;
  options.cullMode = VK_CULL_MODE_NONE;
  MeshPipeline pipeline(ctx(), options);
  const GpuMesh mesh(ctx(), scene);
  const gpu::GpuImage texture = gpu::uploadTexture(ctx(), Image8(8, 8, 200));
  const gpu::Sampler sampler = gpu::createLinearSampler(ctx().vkDevice());
  const VkDescriptorSet set = pipeline.textureSet(texture.view(), sampler.get());
  const int w = 800, h = 900;
  auto photographMask = [&](const View& view) {  // white where the person is
    const ViewProjection vp = makeViewProjection(view, w, h);
    OffscreenTarget target(ctx(), uint32_t(w), uint32_t(h));
    ctx().immediate([&](VkCommandBuffer cmd) {
      target.begin(cmd, glm::vec4(0.0f));
      pipeline.bind(cmd, set);
      shader_abi::MeshPush push{};
      push.mvp =
          glm::scale(glm::mat4(1.0f), glm::vec3(1, -1, 1)) * vp.depthClipFromModel(b.center(), glm::length(b.size()));
      push.lightDir = glm::vec4(0, 0, 1, 1);
      push.tint = glm::vec4(1.0f);
      pipeline.push(cmd, push);
      mesh.draw(cmd);
      target.end(cmd);
    });
    Image8 mask = target.readColor(ctx());
    for (size_t i = 0; i < mask.pixels.size(); i += 4) {
      const uint8_t v = mask.pixels[i + 3] ? 255 : 0;
      mask.pixels[i] = mask.pixels[i + 1] = mask.pixels[i + 2] = v;
      mask.pixels[i + 3] = 255;
    }
    return mask;
  };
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
