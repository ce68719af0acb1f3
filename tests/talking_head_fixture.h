// A talking head for GPU tests: the generic head with a procedural face map,
// hair and eyes, its rig, and a one-frame renderer.
#pragma once

#include "animation/animation_rig.h"
#include "projection/cylinder.h"
#include "gpu_test.h"
#include "hair/hair_mesh.h"
#include "head/mouth.h"
#include "render/offscreen_target.h"
#include "render/talking_head.h"

#include <memory>

namespace facestyler::test {

inline HeadAssets proceduralAssets(const GenericHead& head) {
  const CylinderProjection cylinder = CylinderProjection::fit(head.skin);
  HeadAssets a;
  a.skin = withCylinderUvs(head.skin, cylinder);
  a.faceMap = Image8(512, 512);
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x) {
      uint8_t* p = a.faceMap.at(x, y);
      p[0] = uint8_t(170 + 60 * ((x / 8 + y / 8) % 2));
      p[1] = uint8_t(120 + (x * 7 + y * 3) % 90);
      p[2] = uint8_t(100 + (y * 5) % 80);
      p[3] = 255;
    }
  const HairMesh hair = buildHairMesh(fitHairHemisphere(head));
  a.hair = hairRenderMesh(hair, hairCylinder(hair, cylinder));
  a.hairMap = Image8(64, 64);
  for (int i = 0; i < 64 * 64; ++i) {
    a.hairMap.pixels[size_t(i) * 4 + 0] = uint8_t(40 + (i % 7) * 9);
    a.hairMap.pixels[size_t(i) * 4 + 1] = 30;
    a.hairMap.pixels[size_t(i) * 4 + 2] = 20;
    a.hairMap.pixels[size_t(i) * 4 + 3] = 255;
  }
  a.leftEye = head.leftEye;
  a.rightEye = head.rightEye;
  a.eyeTexture = head.eyeTexture;
  a.mouth = buildMouthInterior(head).mesh;
  a.mouthMap = mouthTexture();
  return a;
}

class TalkingHeadTest : public GpuTest {
protected:
  static constexpr uint32_t kSize = 256;
  static const GenericHead& head() {
    static const GenericHead h = loadMakeHumanHead();
    return h;
  }
  static const AnimationRig& rig() {
    static const AnimationRig r = buildAnimationRig(head());
    return r;
  }
  void SetUp() override {
    GpuTest::SetUp();
    scene_ = std::make_unique<TalkingHead>(ctx(), proceduralAssets(head()), rig(), VK_FORMAT_R8G8B8A8_SRGB,
                                           VK_FORMAT_D32_SFLOAT, 1);
    target_ = std::make_unique<OffscreenTarget>(ctx(), kSize, kSize);
  }
  void TearDown() override {
    scene_.reset();
    target_.reset();
    GpuTest::TearDown();
  }
  Image8 render(const FapValues& values) {
    scene_->head().update(0, values);
    ctx().immediate([&](VkCommandBuffer cmd) {
      scene_->begin(cmd, target_->extent(), target_->colorAttachment(), target_->depthAttachment(),
                    glm::vec4(0.1f, 0.1f, 0.3f, 1.0f));
      scene_->draw(cmd, 0, target_->extent());
      target_->end(cmd);
    });
    return target_->readColor(ctx());
  }
  // Pixel position of a model-space point in the rendered image.
  glm::vec2 project(const glm::vec3& p) const {
    const glm::mat4 vp = scene_->camera().viewProj(1.0f, scene_->head().center(), scene_->head().radius());
    const glm::vec4 c = vp * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(c) / c.w;
    return {(ndc.x * 0.5f + 0.5f) * float(kSize), (0.5f - ndc.y * 0.5f) * float(kSize)};
  }
  static size_t changedPixels(const Image8& a, const Image8& b, glm::ivec2 lo, glm::ivec2 hi, int threshold = 6) {
    size_t n = 0;
    for (int y = std::max(lo.y, 0); y < std::min(hi.y, a.height); ++y)
      for (int x = std::max(lo.x, 0); x < std::min(hi.x, a.width); ++x) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c])));
        n += d > threshold;
      }
    return n;
  }
  std::unique_ptr<TalkingHead> scene_;
  std::unique_ptr<OffscreenTarget> target_;
};

}  // namespace facestyler::test
