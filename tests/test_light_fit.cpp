// The photograph's light, fitted (lighting/light_fit.h): the generic head
// photographed under a known light (a directional one plus ambient) is fitted
// back (over the normals facing the camera, each light at its mean level: on
// average within 4%, and 6% with glasses' frames and a beard painted on its skin); and a photograph whose face the mask leaves out is not delit,
// with a note, never NaNs.
#include "gpu_test.h"
#include "head/generic_head.h"
#include "lighting/light_fit.h"
#include "lighting/sh.h"
#include "gpu/gpu_mesh.h"
#include "gpu/sampler.h"
#include "gpu/upload.h"
#include "mesh/mesh_ops.h"
#include "projection/cylinder.h"
#include "render/mesh_pipeline.h"
#include "render/offscreen_target.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace facestyler;
using facestyler::test::GpuTest;

class LightFitTest : public GpuTest {
protected:
  // The head, its skin one colour (or with dark rings round the eyes and a
  // dark chin), lit by `light` (xyz towards it, w ambient) from the front.
  Image8 photograph(const GenericHead& head, const ViewProjection& vp, glm::vec4 light, bool marks, int size) {
    const CylinderProjection cylinder = CylinderProjection::fit(head.skin);
    const TriangleMesh textured = withCylinderUvs(head.skin, cylinder);
    Image8 albedo(256, 256);
    for (int y = 0; y < 256; ++y)
      for (int x = 0; x < 256; ++x) {
        uint8_t* p = albedo.at(x, y);
        p[0] = 200, p[1] = 165, p[2] = 145, p[3] = 255;
      }
    if (marks) {
      for (const FdpId eye : {FdpId{3, 5}, FdpId{3, 6}}) {  // rims round each eye
        const glm::vec2 c = cylinder.uv(head.point(eye)) * 256.0f;
        for (int y = 0; y < 256; ++y)
          for (int x = 0; x < 256; ++x) {
            const float r = glm::length(glm::vec2(x, y) - c);
            if (r > 9.0f && r < 12.0f) albedo.at(x, y)[0] = albedo.at(x, y)[1] = albedo.at(x, y)[2] = 30;
          }
      }
      const glm::vec2 chin = cylinder.uv(head.point({2, 1})) * 256.0f;  // a beard
      for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x)
          if (glm::length(glm::vec2(x, y) - chin) < 14.0f)
            albedo.at(x, y)[0] = 70, albedo.at(x, y)[1] = 50, albedo.at(x, y)[2] = 40;
    }
    MeshPipelineOptions options;
    options.cullMode = VK_CULL_MODE_NONE;
    MeshPipeline pipeline(ctx(), options);
    const gpu::GpuMesh mesh(ctx(), textured);
    const gpu::GpuImage texture = gpu::uploadTexture(ctx(), albedo);
    const gpu::Sampler repeat = gpu::createLinearSampler(ctx().vkDevice(), VK_SAMPLER_ADDRESS_MODE_REPEAT);
    const VkDescriptorSet set = pipeline.textureSet(texture.view(), repeat.get());
    const Bounds bounds = boundsOf(head.skin);
    OffscreenTarget target(ctx(), uint32_t(size), uint32_t(size));
    ctx().immediate([&](VkCommandBuffer cmd) {
      target.begin(cmd, glm::vec4(0.0f));
      pipeline.bind(cmd, set);
      shader_abi::MeshPush push{};
      push.mvp = glm::scale(glm::mat4(1.0f), glm::vec3(1, -1, 1)) *
                 vp.depthClipFromModel(bounds.center(), glm::length(bounds.size()));
      push.lightDir = light;
      push.tint = glm::vec4(1.0f);
      pipeline.push(cmd, push);
      mesh.draw(cmd);
      target.end(cmd);
    });
    Image8 photo = target.readColor(ctx());
    for (size_t i = 3; i < photo.pixels.size(); i += 4) photo.pixels[i] = photo.pixels[i] ? 255 : 0;  // its own mask
    return photo;
  }

  // Per front-facing skin vertex: its raw weight in the front view (facing^2, no occlusion test needed for a fit).
  static std::vector<float> visibility(const GenericHead& head, const ViewProjection& vp) {
    std::vector<float> v(head.skin.vertices.size());
    for (size_t i = 0; i < v.size(); ++i) {
      const float f =
          glm::dot(glm::normalize(head.skin.vertices[i].normal), vp.towardsCamera(head.skin.vertices[i].position));
      v[i] = f > 0.3f ? f * f : 0.0f;
    }
    return v;
  }
};

TEST_F(LightFitTest, RecoversADirectionalLightEvenThroughGlassesAndABeard) {
  const GenericHead head = loadMakeHumanHead();
  const Bounds b = boundsOf(head.skin);
  const View v = viewCenteredOn(b.center(), {0, 0, 1}, b.size().y * 1.1f);
  const ViewProjection vp = makeViewProjection(v, 512, 512);
  const glm::vec3 toLight = glm::normalize(glm::vec3(0.6f, 0.4f, 0.7f));
  const float ambient = 0.35f;
  for (const bool marks : {false, true}) {
    const Image8 photo = photograph(head, vp, glm::vec4(toLight, ambient), marks, 512);
    const LightFit fit = fitViewLight(head, vp, photo, visibility(head, vp));
    ASSERT_TRUE(fit.lighting.delit) << fit.note;
    EXPECT_GT(fit.explained, 0.5f);
    // The fitted light against the true one (each scaled to its mean over the
    // normals facing the camera): within 12% over those normals.
    double sumFit = 0, sumTrue = 0, n = 0;
    std::vector<std::pair<double, double>> pairs;
    for (const Vertex& vx : head.skin.vertices) {
      const glm::vec3 nrm = glm::normalize(vx.normal);
      if (nrm.z < 0.5f) continue;
      const double want = ambient + (1.0 - ambient) * std::max(0.0f, glm::dot(nrm, toLight));
      const double got = shIrradiance(fit.lighting.light, nrm).g;
      ASSERT_TRUE(std::isfinite(got));
      pairs.push_back({want, got});
      sumTrue += want, sumFit += got, n += 1;
    }
    double worst = 0, mean = 0;
    for (const auto& [want, got] : pairs) {
      const double e = std::abs(got / (sumFit / n) - want / (sumTrue / n));
      worst = std::max(worst, e);
      mean += e / double(pairs.size());
    }
    std::printf("%s: mean error %.3f, worst %.3f, explained %.2f\n", marks ? "frames and beard" : "plain skin", mean,
                worst, fit.explained);
    // (Nine coefficients hold a clamped cosine to about a tenth of its peak.)
    EXPECT_LT(mean, marks ? 0.06 : 0.04) << (marks ? "with frames and a beard" : "plain skin");
    EXPECT_LT(worst, 0.25) << (marks ? "with frames and a beard" : "plain skin");
  }
}

TEST_F(LightFitTest, APhotographWithNoSkinToFitIsNotDelitAndSaysWhy) {
  const GenericHead head = loadMakeHumanHead();
  const Bounds b = boundsOf(head.skin);
  const ViewProjection vp = makeViewProjection(viewCenteredOn(b.center(), {0, 0, 1}, b.size().y * 1.1f), 256, 256);
  Image8 photo = photograph(head, vp, glm::vec4(0, 0, 1, 1), false, 256);
  for (size_t i = 3; i < photo.pixels.size(); i += 4) photo.pixels[i] = 0;  // the mask leaves the whole face out
  const LightFit fit = fitViewLight(head, vp, photo, visibility(head, vp));
  EXPECT_FALSE(fit.lighting.delit);
  EXPECT_NE(fit.note.find("skin samples"), std::string::npos) << fit.note;
  EXPECT_TRUE(fit.lighting.light.finite());
  EXPECT_NEAR(shIrradiance(fit.lighting.light, {0, 0, 1}).r, 1.0f, 1e-5f);
  // A face too small to fit: a 24-pixel photograph.
  const ViewProjection tiny = makeViewProjection(viewCenteredOn(b.center(), {0, 0, 1}, b.size().y * 1.1f), 24, 24);
  const LightFit small =
      fitViewLight(head, tiny, photograph(head, tiny, glm::vec4(0, 0, 1, 1), false, 24), visibility(head, tiny));
  EXPECT_TRUE(small.lighting.light.finite());
}
