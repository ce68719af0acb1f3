// Golden preview: the generic head with a procedural face map, hair and eyes.
#include "golden.h"
#include "render/head_preview.h"
#include "talking_head_fixture.h"

using namespace facestyler;
using facestyler::test::GpuTest;

class PreviewGolden : public GpuTest {};

TEST_F(PreviewGolden, GenericHeadPreviewMatchesGolden) {
  const GenericHead head = loadMakeHumanHead();
  const HeadAssets assets = test::proceduralAssets(head);
  const AnimationRig rig = buildAnimationRig(head);
  const Image8 front = renderHeadPreview(ctx(), assets, rig, 0.0f, 256);
  const Image8 side = renderHeadPreview(ctx(), assets, rig, 35.0f, 256);
  EXPECT_TRUE(test::matchesGoldenFile(front, "preview_front"));
  EXPECT_TRUE(test::matchesGoldenFile(side, "preview_three_quarter"));
  EXPECT_NE(front.pixels, side.pixels);
}
