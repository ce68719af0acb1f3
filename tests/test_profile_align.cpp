// Side photographs aligned from their profile: the generic head with its hair
// is photographed from the left and the right; starting from an alignment a
// centimetre off, the profile brings the view back within two millimetres.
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

using namespace facestyler;
using facestyler::test::GpuTest;

class ProfileAlign : public GpuTest {};

TEST_F(ProfileAlign, SideViewsFindTheHeadFromTheirSilhouette) {
  const GenericHead head = loadMakeHumanHead();
  TriangleMesh scene = withCylinderUvs(head.skin, CylinderProjection::fit(head.skin));
  const HairMesh hair = buildHairMesh(fitHairHemisphere(head));
  const TriangleMesh hairMesh = hairRenderMesh(hair, hairCylinder(hair, CylinderProjection::fit(head.skin)));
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
  for (const glm::vec3 camera : {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0)}) {
    View truth = viewCenteredOn(b.center() + glm::vec3(0.0f, -0.05f, 0.0f), camera, 0.45f);
    truth.name = camera.x > 0 ? "left" : "right";
    const int w = 800, h = 900;
    const ViewProjection vp = makeViewProjection(truth, w, h);
    OffscreenTarget target(ctx(), uint32_t(w), uint32_t(h));
    ctx().immediate([&](VkCommandBuffer cmd) {
      target.begin(cmd, glm::vec4(0.0f));
      pipeline.bind(cmd, set);
      shader_abi::MeshPush push{};
      push.mvp = glm::scale(glm::mat4(1.0f), glm::vec3(1, -1, 1)) * vp.depthClipFromModel(b.center(), glm::length(b.size()));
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
    View start = truth;
    start.imageTranslate += glm::vec2(0.012f, -0.009f);
    const ProfileAlignment a = alignProfile(start, mask, head);
    ASSERT_TRUE(a.aligned) << truth.name;
    EXPECT_LT(glm::length(a.view.imageTranslate - truth.imageTranslate), 0.002f)
        << truth.name << ": off by " << 1000.0f * glm::length(a.view.imageTranslate - truth.imageTranslate) << " mm";
    // Aligning again moves nothing.
    const ProfileAlignment again = alignProfile(a.view, mask, head);
    ASSERT_TRUE(again.aligned);
    EXPECT_LT(glm::length(again.shiftPixels), 2.0f) << truth.name;
    // An empty silhouette aligns nothing.
    EXPECT_FALSE(alignProfile(start, Image8(w, h, 0), head).aligned);
  }
}
