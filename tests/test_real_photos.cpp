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
#include "animation/eyewear.h"
#include "pipeline/playable_head.h"
#include "render/head_preview.h"
#include "image/resample.h"
#include "segment/person_mask.h"

#include <algorithm>
#include <map>
#include <filesystem>
#include <vector>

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

// One row of the reconstruction guide's figure: the photograph and the person its mask
// keeps (on dark grey), each 256 pixels tall, then the renders.
Image8 figureRow(const Image8& photo, const Image8& mask, const std::vector<const Image8*>& renders) {
  const int h = 256, w = std::max(1, photo.width * h / photo.height);
  const Image8 small = boxResize(photo, w, h), smallMask = boxResize(mask, w, h);
  Image8 row(2 * w + int(renders.size()) * h, h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::copy_n(small.at(x, y), 4, row.at(x, y));
      uint8_t* cut = row.at(w + x, y);
      if (isPerson(smallMask.at(x, y))) std::copy_n(small.at(x, y), 4, cut);
      else
        cut[0] = cut[1] = cut[2] = 0x24;
      cut[3] = 255;
    }
  for (size_t i = 0; i < renders.size(); ++i)
    for (int y = 0; y < h; ++y) std::copy_n(renders[i]->at(0, y), size_t(h) * 4, row.at(2 * w + int(i) * h, y));
  return row;
}

class RealPhotos : public GpuTest {};

TEST_F(RealPhotos, PortraitsBecomeHeadsThatLookRightFromEveryAngle) {
  preloadLandmarkModel();
  const GenericHead generic = loadMakeHumanHead();
  std::vector<Image8> rows;
  for (const Portrait& portrait : kPortraits) {
    SCOPED_TRACE(portrait.name);
    ASSERT_TRUE(std::filesystem::exists(portrait.path))
        << portrait.path << " (Debian packages python-matplotlib-data, python3-skimage)";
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
    const HeadBuild build = bakeHead(ctx(), generic, {.project = init.output, .options = options}).build;
    const AnimationRig rig = headRig(build);
    FapValues open{};
    open[2] = 1000;  // open_jaw
    // Every side: the front, three-quarters, profiles, the back, from above and below, the mouth open.
    struct Still {
      const char* name;
      float yaw, pitch;
      const FapValues* values;
    };
    const FapValues rest{};
    const Still stills[] = {{"front", 0, 3, &rest},    {"left45", 45, 3, &rest},   {"right45", -45, 3, &rest},
                            {"left90", 90, 3, &rest},  {"right90", -90, 3, &rest}, {"back180", 180, 3, &rest},
                            {"above30", 0, 30, &rest}, {"below30", 0, -30, &rest}, {"open_mouth", 20, 3, &open}};
    std::map<std::string, Image8> images;
    const std::string n = std::string("real_") + portrait.name;
    for (const Still& st : stills) {
      images[st.name] = renderHeadStill(ctx(), build.assets, rig, st.yaw, st.pitch, 256, *st.values);
      saveImage(dir / (std::string(st.name) + ".png"), images[st.name]);
      EXPECT_TRUE(test::matchesGoldenFile(images[st.name], n + "_" + st.name));
    }
    const Image8 &front = images["front"], &left = images["left45"], &right = images["right45"],
                 &mouth = images["open_mouth"];
    // The head from every side: hair over the back (the cap and white hair,
    // or hair to below the ears), shoulders under it.
    EXPECT_TRUE(build.shape.hairStyle.hair) << build.shape.hairStyle.evidence;
    EXPECT_TRUE(build.assets.bust.has_value());
    EXPECT_FALSE(build.maps.background.empty());
    if (std::string(portrait.name) == "astronaut") {
      EXPECT_NE(build.shape.hairStyle.length, HairLength::Short) << build.shape.hairStyle.evidence;
      EXPECT_TRUE(build.shape.hairStyle.overEars) << build.shape.hairStyle.evidence;
    }
    // Glasses: Grace Hopper's frames are found and the blink leaves them where they are.
    const Eyewear eyewear = detectEyewear(build.assets.faceMap, build.assets.skin, build.shape.head);
    EXPECT_EQ(eyewear.found(), std::string(portrait.name) == "grace_hopper");
    if (eyewear.found()) {
      const AnimationRig plain = buildAnimationRig(build.shape.head);
      FapValues blink{};
      for (int f : {19, 20, 21, 22}) blink[size_t(f - 1)] = 1024;
      const std::vector<glm::vec3> loose = deformSkin(build.shape.head, plain, blink),
                                   held = deformSkin(build.shape.head, rig, blink);
      size_t still = 0;
      for (size_t v = 0; v < held.size(); ++v) {
        const float before = glm::length(loose[v] - build.shape.head.skin.vertices[v].position);
        const float now = glm::length(held[v] - build.shape.head.skin.vertices[v].position);
        EXPECT_LE(now, before + 1e-6f);
        if (before > 0.0005f && now < 1e-6f) ++still;  // moved by the blink before, held now
      }
      EXPECT_GT(still, 10u) << "no lid vertex on the rims was held";
      const Image8 blinking = renderHeadStill(ctx(), build.assets, rig, 0.0f, 3.0f, 256, blink);
      EXPECT_TRUE(test::matchesGoldenFile(blinking, n + "_blink"));
    }
    const Image8 photo = loadImage8(portrait.path);
    rows.push_back(figureRow(photo,
                             loadPersonMask(dir / "project" / *report.project.views[0].mask, photo.width, photo.height),
                             {&images["right90"], &right, &front, &left, &images["left90"], &images["back180"],
                              &images["above30"], &images["below30"], &mouth}));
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
  // The reconstruction guide's figure (docs/real_photos.png): the rows one above the other.
  int width = 0, height = 0;
  for (const Image8& r : rows) width = std::max(width, r.width), height += r.height;
  Image8 figure(width, height, 0);
  for (size_t i = 0, top = 0; i < rows.size(); top += size_t(rows[i].height), ++i)
    for (int y = 0; y < rows[i].height; ++y)
      std::copy_n(rows[i].at(0, y), size_t(rows[i].width) * 4, figure.at(0, int(top) + y));
  for (size_t i = 3; i < figure.pixels.size(); i += 4) figure.pixels[i] = 255;
  saveImage(test::artifactDir() / "real_photos.png", figure);
}
