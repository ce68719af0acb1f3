// The reconstruction's stages (pipeline/internal/head_stages.h), each run
// alone on a real portrait: what each one makes, and that running them by
// hand, in order, gives bakeHead's head byte for byte (no stage depends on
// anything but its inputs).
#include "gpu_test.h"
#include "head/head_cache.h"
#include "landmarks/face_landmarks.h"
#include "pipeline/head_builder.h"
#include "pipeline/internal/head_stages.h"
#include "pipeline/project_init.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace facestyler {
namespace {

using test::GpuTest;

const std::filesystem::path kGrace = "/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg";

class HeadStages : public GpuTest {
protected:
  static void SetUpTestSuite() {
    preloadLandmarkModel();
    generic_ = new GenericHead(loadMakeHumanHeadCached());
    const std::filesystem::path dir = test::artifactDir() / "head_stages";
    std::filesystem::remove_all(dir);
    InitRequest init;
    init.front = kGrace;
    init.output = dir / "g.fsp";
    initProject(*generic_, init);
    project_ = new std::filesystem::path(init.output);
  }
  static void TearDownTestSuite() {
    delete generic_;
    delete project_;
  }
  static BuildOptions small() {
    BuildOptions o;
    o.faceMapSize = 256;
    o.hairMapSize = 128;
    o.previews = false;
    return o;
  }
  static GenericHead* generic_;
  static std::filesystem::path* project_;
};
GenericHead* HeadStages::generic_ = nullptr;
std::filesystem::path* HeadStages::project_ = nullptr;

bool samePixels(const Image8& a, const Image8& b) {
  return a.width == b.width && a.height == b.height && a.pixels == b.pixels;
}

TEST_F(HeadStages, ByHandInOrderTheyGiveBakeHeadsHead) {
  ASSERT_TRUE(std::filesystem::exists(kGrace)) << "Debian package python-matplotlib-data";
  const BuildOptions options = small();
  const BakedHead whole = bakeHead(ctx(), *generic_, {.project = *project_, .options = options});

  // load
  FdpFile placed;
  const Project project = readBakeProject(*project_, placed);
  const std::vector<BakePhoto> photos = loadBakePhotos(project, *project_, options.maxPhotoSize);
  ASSERT_EQ(photos.size(), 1u);
  EXPECT_TRUE(photos[0].masked);  // init segments the portrait
  // calibrate
  HeadBuild b = calibrateHead(*generic_, placed.points);
  for (size_t i = 0; i < kFaceFdpCount; ++i)
    if (placed.points.face[i]) EXPECT_LT(glm::length(b.shape.head.fdp[i] - *placed.points.face[i]), 1e-4f) << i;
  EXPECT_FALSE(b.assets.faceMap.pixels.size());  // no map before the bake
  BakeViews views = uploadViews(ctx(), b.shape, photos);
  ASSERT_EQ(views.views.size(), 1u);
  EXPECT_EQ(views.front, 0u);
  ASSERT_TRUE(views.colours.skin && views.colours.hair);
  styleHair(b, photos[0], views);
  ASSERT_TRUE(b.shape.hairStyle.hair) << b.shape.hairStyle.evidence;
  ASSERT_TRUE(b.assets.hair && b.assets.hairBlended);
  EXPECT_EQ(b.shape.hairEdge.size(), b.assets.hair->vertices.size());  // seam copies carry their edge
  // fit lights
  Baker baker(ctx());
  const VertexWeights weights =
      baker.visibility(b.shape.head.skin, b.shape.head.skin, views.views, faceBakeSettings(options, views.colours));
  std::vector<std::string> notes;
  b.maps.lighting = fitLights(b.shape.head, views.views, photos, views.front, weights,
                              [&](const std::string& n) { notes.push_back(n); });
  ASSERT_EQ(b.maps.lighting.views.size(), 1u);
  EXPECT_TRUE(b.maps.lighting.views[0].delit) << (notes.empty() ? "" : notes[0]);
  EXPECT_EQ(b.maps.lighting.views[0].view, photos[0].view.name);
  EXPECT_GT(views.views[0].shadingFloor, 0.0f);  // the light now divides out of the photograph
  b.assets.light = b.maps.lighting.views.front().light;
  // bake maps
  const Image8 body = fitBust(b, photos[0], views.views[0], options);
  ASSERT_FALSE(body.empty());
  EXPECT_FALSE(b.maps.background.empty());
  EXPECT_NE(b.shape.shoulderScale, 1.0f);  // the shoulders fitted to hers
  const std::vector<MapBake> maps = mapBakes(ctx(), b, views, photos, weights, body, options);
  ASSERT_EQ(maps.size(), 3u);
  EXPECT_EQ(maps[0].kind, MapKind::Face);
  EXPECT_EQ(maps[1].kind, MapKind::Hair);
  EXPECT_EQ(maps[2].kind, MapKind::Bust);
  EXPECT_EQ(maps[1].occluders.vertices.size(), b.shape.head.skin.vertices.size() + b.assets.hair->vertices.size());
  EXPECT_EQ(maps[2].occluders.triangleCount(), maps[1].occluders.triangleCount() + b.assets.bust->triangleCount());
  ASSERT_TRUE(maps[2].photo);  // the bust's own photograph, masked to the body
  EXPECT_EQ(maps[2].views.size(), 1u);
  EXPECT_EQ(maps[2].views[0].photo, maps[2].photo.get());
  std::vector<size_t> heard;
  const std::vector<BakeResult> baked = bakeMaps(baker, maps, [&](size_t i) { heard.push_back(i); });
  EXPECT_EQ(heard, (std::vector<size_t>{0, 1, 2}));
  // A map baked alone, by another baker, is the one baked in the loop.
  Baker other(ctx());
  const BakeResult hairAlone = bakeMaps(other, std::span(&maps[1], 1)).front();
  EXPECT_TRUE(samePixels(hairAlone.map, baked[1].map));
  // finish
  std::vector<FinishedMap> finished = finishMaps(maps, baked, b.assets.light);
  ASSERT_EQ(finished.size(), 3u);
  size_t opaque = 0;
  for (size_t i = 3; i < finished[2].albedo.pixels.size(); i += 4) opaque += finished[2].albedo.pixels[i] == 255;
  EXPECT_EQ(opaque * 4, finished[2].albedo.pixels.size());  // the bust: nothing shows through
  placeMaps(b, maps, std::move(finished));
  finishEyes(b, photos[0]);
  EXPECT_FALSE(b.maps.iris.empty());

  // The same head as bakeHead's.
  EXPECT_TRUE(samePixels(b.assets.faceMap, whole.build.assets.faceMap));
  EXPECT_TRUE(samePixels(b.maps.shadedFaceMap, whole.build.maps.shadedFaceMap));
  EXPECT_TRUE(samePixels(b.maps.coverage, whole.build.maps.coverage));
  EXPECT_TRUE(samePixels(b.assets.hairMap, whole.build.assets.hairMap));
  EXPECT_TRUE(samePixels(b.maps.shadedHairMap, whole.build.maps.shadedHairMap));
  EXPECT_TRUE(samePixels(b.assets.bustMap, whole.build.assets.bustMap));
  EXPECT_TRUE(samePixels(b.maps.background, whole.build.maps.background));
  EXPECT_TRUE(samePixels(b.maps.iris, whole.build.maps.iris));
  EXPECT_EQ(b.shape.fdp.hairUv, whole.build.shape.fdp.hairUv);
  EXPECT_EQ(b.shape.shoulderScale, whole.build.shape.shoulderScale);
  EXPECT_EQ(baked[0].weights.weight, whole.faceWeights.weight);
}

TEST_F(HeadStages, WithoutTheBustTwoMapsAreBaked) {
  BuildOptions options = small();
  options.bust = false;
  const BakedHead whole = bakeHead(ctx(), *generic_, {.project = *project_, .options = options});
  EXPECT_FALSE(whole.build.assets.bust);
  EXPECT_TRUE(whole.build.assets.bustMap.empty());
  EXPECT_TRUE(whole.build.maps.background.empty());  // the body is not segmented either
  EXPECT_FALSE(whole.build.assets.faceMap.empty());
  EXPECT_FALSE(whole.build.assets.hairMap.empty());
}

TEST_F(HeadStages, AFaultInTheFrontViewNamesTheView) {
  // The photograph's scale puts the eyelids under 2 pixels apart: the iris cannot be cut.
  FdpFile placed;
  const Project project = readBakeProject(*project_, placed);
  std::vector<BakePhoto> photos = loadBakePhotos(project, *project_, 512);
  HeadBuild b = calibrateHead(*generic_, placed.points);
  photos[0].view.imageScale *= 1000.0f;  // the head a few pixels tall
  try {
    finishEyes(b, photos[0]);
    FAIL() << "an iris cut from eyes a pixel wide";
  } catch (const ViewError& e) {
    EXPECT_NE(std::string(e.what()).find("view \"" + photos[0].view.name + "\""), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace facestyler
