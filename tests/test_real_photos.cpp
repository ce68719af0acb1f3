// The whole automatic pipeline on the real portraits Debian ships (Grace Hopper
// from python-matplotlib-data, the scikit-image astronaut): init (face, pose,
// masks, skull and hair from the outline) and bake, then the head from the
// front, from +-45 degrees and with the mouth open, held as golden images.
#include "golden.h"
#include "gpu_test.h"
#include "image/image_io.h"
#include "landmarks/face_landmarks.h"
#include "pipeline/head_builder.h"
#include "pipeline/project_init.h"
#include "render/head_preview.h"

#include <filesystem>

using namespace facestyler;
using facestyler::test::GpuTest;

namespace {

struct Portrait {
  const char* name;
  const char* path;
};
const Portrait kPortraits[] = {
    {"grace_hopper", "/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg"},
    {"astronaut", "/usr/lib/python3/dist-packages/skimage/data/astronaut.png"},
};

}  // namespace

class RealPhotos : public GpuTest {};

TEST_F(RealPhotos, PortraitsBecomeHeadsThatLookRightFromEveryAngle) {
  preloadLandmarkModel();
  const GenericHead generic = loadMakeHumanHead();
  for (const Portrait& portrait : kPortraits) {
    SCOPED_TRACE(portrait.name);
    ASSERT_TRUE(std::filesystem::exists(portrait.path)) << portrait.path << " (Debian packages python-matplotlib-data, python3-skimage)";
    const std::filesystem::path dir = test::artifactDir() / "real_photos" / portrait.name;
    std::filesystem::remove_all(dir);
    InitRequest init;
    init.front = portrait.path;
    init.output = dir / "project" / "p.fsp";
    const InitReport report = initProject(generic, init);
    for (const std::string& line : report.lines) std::printf("%s\n", line.c_str());
    EXPECT_TRUE(report.warnings.empty());
    ASSERT_EQ(report.project.views.size(), 1u);
    ASSERT_TRUE(report.project.views[0].mask);  // segmented
    BuildOptions options;
    options.faceMapSize = 1024;
    options.hairMapSize = 512;
    options.previews = false;
    const HeadBuild build = buildHead(ctx(), generic, init.output, options);
    const AnimationRig rig = buildAnimationRig(build.head);
    FapValues open{};
    open[2] = 1000;  // open_jaw
    const Image8 front = renderHeadPreview(ctx(), build.assets, rig, 0.0f, 256);
    const Image8 left = renderHeadPreview(ctx(), build.assets, rig, 45.0f, 256);
    const Image8 right = renderHeadPreview(ctx(), build.assets, rig, -45.0f, 256);
    const Image8 mouth = renderHeadPreview(ctx(), build.assets, rig, 20.0f, 256, open);
    const std::string n = std::string("real_") + portrait.name;
    for (const auto& [image, view] : {std::pair{&front, "front"}, {&left, "left45"}, {&right, "right45"}, {&mouth, "open_mouth"}}) {
      saveImage(dir / (std::string(view) + ".png"), *image);
      EXPECT_TRUE(test::matchesGoldenFile(*image, n + "_" + view));
    }
    // No background in the head: the map's seen texels are the person's (not the flag's or the sky's blue).
    size_t seen = 0, blue = 0;
    const Image8& map = build.assets.faceMap;
    for (size_t i = 0; i < map.pixels.size(); i += 4) {
      if (map.pixels[i + 3] != 255) continue;
      ++seen;
      blue += map.pixels[i + 2] > map.pixels[i] + 40 && map.pixels[i + 2] > 120;
    }
    EXPECT_GT(seen, map.pixels.size() / 4 / 10);
    EXPECT_LT(double(blue) / double(seen), 0.005) << "sky or flag blue in the face map";
  }
}
