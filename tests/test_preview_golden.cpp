// Golden preview: the generic head with a procedural face map, hair and eyes.
#include "bake/cylinder.h"
#include "golden.h"
#include "gpu_test.h"
#include "hair/hair_mesh.h"
#include "render/head_scene.h"

using namespace facestyler;
using facestyler::test::GpuTest;

class PreviewGolden : public GpuTest {};

TEST_F(PreviewGolden, GenericHeadPreviewMatchesGolden) {
  const GenericHead head = loadMakeHumanHead();
  const CylinderProjection cylinder = CylinderProjection::fit(head.skin);
  HeadAssets assets;
  assets.skin = withCylinderUvs(head.skin, cylinder);
  assets.faceMap = Image8(256, 256);
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) {
      uint8_t* p = assets.faceMap.at(x, y);
      const bool grid = (x % 32) < 2 || (y % 32) < 2;
      p[0] = grid ? 40 : uint8_t(180 + x / 8);
      p[1] = grid ? 40 : uint8_t(140 + y / 8);
      p[2] = grid ? 40 : 120;
      p[3] = 255;
    }
  const HairMesh hair = buildHairMesh(fitHairHemisphere(head));
  assets.hair = hairRenderMesh(hair, hairCylinder(hair, cylinder));
  assets.hairMap = Image8(64, 64, 70);
  assets.leftEye = head.leftEye;
  assets.rightEye = head.rightEye;
  assets.eyeTexture = head.eyeTexture;
  const Image8 front = renderHeadPreview(ctx(), assets, 0.0f, 256);
  const Image8 side = renderHeadPreview(ctx(), assets, 35.0f, 256);
  EXPECT_TRUE(test::matchesGoldenFile(front, "preview_front"));
  EXPECT_TRUE(test::matchesGoldenFile(side, "preview_three_quarter"));
  EXPECT_NE(front.pixels, side.pixels);
}
