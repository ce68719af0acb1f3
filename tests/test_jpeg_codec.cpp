// The JPEG path (libjpeg-turbo + libexif directly) against OpenImageIO (through
// the image module) as the oracle: the same pixels for baseline, progressive,
// grey and subsampled files, the same Exif orientation and focal length; CMYK
// left to OpenImageIO; photos come back upright; a truncated file is an error.
#include "core/error.h"
#include "expect_error.h"
#include "image_writers.h"
#include "image/image_io.h"
#include "image/internal/jpeg_codec.h"
#include "image/internal/oiio_module.h"
#include "image/internal/orientation.h"
#include "image/resample.h"
#include "landmarks/face_landmarks.h"
#include "pipeline/head_builder.h"
#include "pipeline/project_init.h"
#include "segment/person_mask.h"
#include "project/project.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <jpeglib.h>
#include <libexif/exif-data.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

using namespace facestyler;
using facestyler::test_images::exifBlock;
namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
  fs::path dir = fs::temp_directory_path() / ("facestyler_jpeg_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

// Four flat quadrants (red, green, blue, white: top-left, top-right, bottom-left,
// bottom-right) with a gentle texture, so both pixels and turns can be checked.
std::uint8_t sample(int x, int y, int c, int w, int h) {
  static const int colours[4][3] = {{220, 30, 30}, {30, 200, 40}, {40, 50, 210}, {235, 235, 235}};
  const int q = (y >= h / 2 ? 2 : 0) + (x >= w / 2 ? 1 : 0);
  return std::uint8_t(std::clamp(colours[q][c] + ((x * 3 + y * 5) % 9) - 4, 0, 255));
}

struct JpegSpec {
  int width = 64, height = 48;
  J_COLOR_SPACE space = JCS_RGB;  // or JCS_GRAYSCALE, JCS_CMYK
  bool progressive = false;
  bool fullChroma = false;  // 4:4:4 instead of libjpeg's 4:2:0
  std::vector<unsigned char> exif;
  const Image8* pixels = nullptr;  // RGB from these instead of the quadrants
};

void writeJpeg(const fs::path& path, const JpegSpec& s) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  jpeg_compress_struct c{};
  jpeg_error_mgr err{};
  c.err = jpeg_std_error(&err);
  jpeg_create_compress(&c);
  jpeg_stdio_dest(&c, f);
  c.image_width = JDIMENSION(s.width);
  c.image_height = JDIMENSION(s.height);
  c.input_components = s.space == JCS_GRAYSCALE ? 1 : s.space == JCS_CMYK ? 4 : 3;
  c.in_color_space = s.space;
  jpeg_set_defaults(&c);
  jpeg_set_quality(&c, 92, TRUE);
  if (s.progressive) jpeg_simple_progression(&c);
  if (s.fullChroma)
    for (int i = 0; i < c.num_components; ++i) c.comp_info[i].h_samp_factor = c.comp_info[i].v_samp_factor = 1;
  jpeg_start_compress(&c, TRUE);
  if (!s.exif.empty()) jpeg_write_marker(&c, JPEG_APP0 + 1, s.exif.data(), unsigned(s.exif.size()));
  std::vector<unsigned char> row(size_t(s.width) * size_t(c.input_components));
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x)
      for (int k = 0; k < c.input_components; ++k)
        row[size_t(x) * size_t(c.input_components) + size_t(k)] =
            s.pixels              ? s.pixels->at(x, y)[k]
            : s.space == JCS_CMYK ? std::uint8_t(255 - sample(x, y, k % 3, s.width, s.height))
                                  : sample(x, y, k, s.width, s.height);
    JSAMPROW r = row.data();
    jpeg_write_scanlines(&c, &r, 1);
  }
  jpeg_finish_compress(&c);
  jpeg_destroy_compress(&c);
  std::fclose(f);
}

struct Oracle {
  Image8 image;  // as stored
  ImageInfo info;
};

Oracle oracle(const fs::path& path) {
  Oracle o;
  oiio::Failure failure;
  EXPECT_TRUE(oiio::api(path.string()).load8({path.string(), {}}, ImageLimits{}, o.image, o.info, failure))
      << failure.message;
  return o;
}

}  // namespace

TEST(Orientation, TurnsEachExifCaseUpright) {
  // Stored 3x2: a b c / d e f. Upright layouts per EXIF 2.3.
  Image8 stored(3, 2);
  for (int i = 0; i < 6; ++i) stored.pixels[size_t(i) * 4] = std::uint8_t('a' + i);
  const char* expected[9] = {"",         "abc/def",  "cba/fed",  "fed/cba", "def/abc",
                             "ad/be/cf", "da/eb/fc", "fc/eb/da", "cf/be/ad"};
  for (int o = 1; o <= 8; ++o) {
    const Image8 up = applyOrientation(stored, o);
    std::string got;
    for (int y = 0; y < up.height; ++y) {
      if (y) got += '/';
      for (int x = 0; x < up.width; ++x) got += char(up.at(x, y)[0]);
    }
    EXPECT_EQ(got, expected[o]) << "orientation " << o;
  }
}

class JpegVariant : public ::testing::TestWithParam<int> {};

TEST_P(JpegVariant, DecodesAsOpenImageIoDoes) {
  JpegSpec spec;
  switch (GetParam()) {
    case 0: break;                              // baseline 4:2:0
    case 1: spec.progressive = true; break;     // progressive
    case 2: spec.space = JCS_GRAYSCALE; break;  // grey
    case 3:
      spec.fullChroma = true;
      spec.width = 61;
      break;  // 4:4:4, odd width
    case 4:
      spec.progressive = true;
      spec.height = 37;
      break;
  }
  const fs::path p = tempDir() / ("variant" + std::to_string(GetParam()) + ".jpg");
  writeJpeg(p, spec);
  ASSERT_TRUE(readJpegHeader(p.string(), {}, {}).decodable);
  const Image8 mine = loadImage8(p);
  const Oracle theirs = oracle(p);
  ASSERT_EQ(mine.width, spec.width);
  ASSERT_EQ(mine.height, spec.height);
  EXPECT_EQ(mine.pixels, theirs.image.pixels) << "variant " << GetParam();
  EXPECT_GT(int(mine.at(2, 2)[0]) - int(mine.at(spec.width - 3, 2)[0]), GetParam() == 2 ? 10 : 100) << "the quadrants";
}

INSTANTIATE_TEST_SUITE_P(Kinds, JpegVariant, ::testing::Range(0, 5));

TEST(JpegCodec, TheGraceHopperPortraitMatchesToo) {
  const fs::path hopper = "/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg";
  const Image8 mine = loadImage8(hopper);
  const Oracle theirs = oracle(hopper);
  EXPECT_EQ(mine.width, 512);
  EXPECT_EQ(mine.height, 600);
  EXPECT_EQ(mine.pixels, theirs.image.pixels);
}

TEST(JpegCodec, ExifOrientationAndFocalLengthAsOpenImageIoReadsThem) {
  for (int o = 1; o <= 8; ++o) {
    JpegSpec spec;
    spec.exif = exifBlock(o, 26 + o);
    const fs::path p = tempDir() / ("oriented" + std::to_string(o) + ".jpg");
    writeJpeg(p, spec);
    const ImageInfo info = probeImage(p);
    EXPECT_EQ(info.orientation, o);
    EXPECT_FLOAT_EQ(info.focalLength35mm, float(26 + o));
    EXPECT_EQ(info.width, swapsSides(o) ? 48 : 64);
    const Oracle theirs = oracle(p);
    EXPECT_EQ(theirs.info.orientation, o) << "OpenImageIO reads another orientation";
    EXPECT_FLOAT_EQ(theirs.info.focalLength35mm, float(26 + o));
    // Loaded upright: the stored pixels turned, and the red quadrant where the turn puts it.
    const Image8 up = loadImage8(p);
    EXPECT_EQ(up.pixels, applyOrientation(theirs.image, o).pixels) << o;
    const int redAt[9] = {0, 0, 1, 3, 2, 0, 1, 3, 2};  // quadrant (0 TL, 1 TR, 2 BL, 3 BR) the stored TL goes to
    const int q = redAt[o];
    const std::uint8_t* px = up.at(q & 1 ? up.width - 4 : 3, q & 2 ? up.height - 4 : 3);
    EXPECT_GT(px[0], 180) << "orientation " << o;
    EXPECT_LT(px[1], 80) << "orientation " << o;
  }
}

TEST(JpegCodec, CmykGoesToOpenImageIo) {
  JpegSpec spec;
  spec.space = JCS_CMYK;
  const fs::path p = tempDir() / "cmyk.jpg";
  writeJpeg(p, spec);
  EXPECT_FALSE(readJpegHeader(p.string(), {}, {}).decodable);
  const Image8 img = loadImage8(p);
  EXPECT_EQ(img.width, 64);
  EXPECT_EQ(img.height, 48);
  EXPECT_EQ(img.pixels, oracle(p).image.pixels);
}

TEST(JpegCodec, TruncatedOrDamagedIsAnErrorNamingTheFile) {
  JpegSpec spec;
  spec.width = 256;
  spec.height = 256;
  const fs::path good = tempDir() / "whole.jpg";
  writeJpeg(good, spec);
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const fs::path cut = tempDir() / "cut.jpg";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  std::string msg;
  EXPECT_EQ(errorKindOf([&] { loadImage8(cut); }, &msg), ErrorKind::Format);
  EXPECT_NE(msg.find("cut.jpg: the JPEG data ends early"), std::string::npos) << msg;
  const fs::path headerOnly = tempDir() / "header_only.jpg";
  std::ofstream(headerOnly, std::ios::binary) << bytes.substr(0, 40);
  EXPECT_EQ(errorKindOf([&] { loadImage8(headerOnly); }, &msg), ErrorKind::Format);
  EXPECT_NE(msg.find("header_only.jpg"), std::string::npos) << msg;
}

// A phone held upright stores its portrait sideways and says so in Exif (6):
// init places the same feature points as on those pixels turned upright by
// hand (OpenImageIO's decoding of the stored pixels, turned, saved as PNG).
TEST(JpegCodec, ASidewaysPhonePortraitInitsLikeTheUprightOne) {
  preloadLandmarkModel();
  const Image8 upright = loadImage8("/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg");
  const Image8 sideways = applyOrientation(upright, 8);  // what the camera stored: turned a quarter anticlockwise
  const fs::path dir = tempDir() / "sideways";
  fs::remove_all(dir);
  fs::create_directories(dir);
  JpegSpec side{sideways.width, sideways.height, JCS_RGB, false, true, exifBlock(6, 28), &sideways};
  writeJpeg(dir / "sideways.jpg", side);
  saveImage(dir / "upright.png", applyOrientation(oracle(dir / "sideways.jpg").image, 6));
  ASSERT_EQ(probeImage(dir / "sideways.jpg").width, upright.width);
  const GenericHead generic = loadMakeHumanHead();
  auto placed = [&](const char* photo) {
    InitRequest r;
    r.front = dir / photo;
    r.output = dir / (std::string(photo) + ".d") / "p.fsp";
    r.segment = false;
    r.focal35mm = 28.0f;
    return readFdpFile(initProject(generic, r).fdp).points;
  };
  const FeaturePointSet a = placed("upright.png"), b = placed("sideways.jpg");
  size_t compared = 0;
  float worst = 0.0f;
  for (size_t i = 0; i < a.face.size(); ++i) {
    ASSERT_EQ(a.face[i].has_value(), b.face[i].has_value()) << i;
    if (!a.face[i]) continue;
    worst = std::max(worst, glm::length(*a.face[i] - *b.face[i]));
    ++compared;
  }
  EXPECT_GT(compared, 60u);
  EXPECT_LT(worst, 1e-6f) << "an FDP moved " << worst * 1000 << " mm between the upright and the sideways photo";
}

// A portrait beyond the decoded budget whole (the Grace Hopper portrait
// enlarged 24 times: 12288 x 14400, 177 megapixels, 675 MiB as RGBA): init
// reads it at half size in the DCT, places the same feature points as on the
// portrait itself, and writes the mask at the size it read, which the bake
// accepts for the photograph (the same shape).
TEST(JpegCodec, AHugePortraitInitsAtTheSizeItNeeds) {
  preloadLandmarkModel();
  const Image8 portrait = loadImage8("/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg");
  const fs::path dir = tempDir() / "huge_portrait";
  fs::remove_all(dir);
  fs::create_directories(dir);
  constexpr int kFactor = 24;
  ASSERT_TRUE(test_images::writeEnlargedJpeg(dir / "huge.jpg", portrait.pixels.data(), portrait.width, portrait.height,
                                             kFactor));
  std::string msg;
  EXPECT_EQ(errorKindOf([&] { probeImage(dir / "huge.jpg"); }, &msg), ErrorKind::Limit) << "not beyond the budget";
  const GenericHead generic = loadMakeHumanHead();
  auto init = [&](const fs::path& photo, const std::string& name) {
    InitRequest r;
    r.front = photo;
    r.output = dir / name / "p.fsp";
    r.focal35mm = 50.0f;
    return initProject(generic, r);
  };
  saveImage(dir / "portrait.png", portrait);
  const InitReport small = init(dir / "portrait.png", "small"), huge = init(dir / "huge.jpg", "huge");
  const FeaturePointSet a = readFdpFile(small.fdp).points, b = readFdpFile(huge.fdp).points;
  std::vector<float> moved;
  for (size_t i = 0; i < a.face.size(); ++i)
    if (a.face[i] && b.face[i]) moved.push_back(glm::length(*a.face[i] - *b.face[i]));
  ASSERT_GT(moved.size(), 80u);
  std::sort(moved.begin(), moved.end());
  const float median = moved[moved.size() / 2], worst = moved.back();
  std::printf("FDPs of the enlarged portrait: median %.2f mm, worst %.2f mm from the portrait's\n", median * 1000,
              worst * 1000);
  // The same head, to the landmarks' own scatter at another resolution (the
  // mouth corners move most: 5 mm).
  EXPECT_LT(median, 0.001f);
  EXPECT_LT(worst, 0.006f);
  ASSERT_EQ(huge.project.views.size(), 1u);
  ASSERT_TRUE(huge.project.views[0].mask);
  const fs::path mask = dir / "huge" / *huge.project.views[0].mask;
  const ImageInfo info = probeImage(mask);
  EXPECT_EQ(info.width, portrait.width * kFactor / 2);  // read at half size
  EXPECT_EQ(info.height, portrait.height * kFactor / 2);
  EXPECT_NO_THROW(loadPersonMask(mask, portrait.width * kFactor, portrait.height * kFactor));
  // The bake reads the photograph at its size and applies the mask.
  const std::vector<BakePhoto> photos = loadBakePhotos(huge.project, dir / "huge" / "p.fsp", 2048);
  ASSERT_EQ(photos.size(), 1u);
  EXPECT_TRUE(photos[0].masked);
  EXPECT_EQ(photos[0].pixels.height, 2048);
  size_t background = 0;
  for (size_t i = 3; i < photos[0].pixels.pixels.size(); i += 4) background += photos[0].pixels.pixels[i] == 0;
  EXPECT_GT(background, photos[0].pixels.pixels.size() / 4 / 10) << "the mask was not applied";
  fs::remove(dir / "huge.jpg");
}

// A JPEG much larger than the caller needs decodes at 1/2, 1/4 or 1/8 of its
// size (never below what is needed), close to the whole image box-filtered.
TEST(JpegCodec, ALargePhotoDecodesSmallerWhenLessIsEnough) {
  JpegSpec spec;
  spec.width = 1600;
  spec.height = 1200;
  const fs::path p = tempDir() / "large.jpg";
  writeJpeg(p, spec);
  const Image8 full = loadImage8(p);
  ASSERT_EQ(full.width, 1600);
  ImageLimits enough;
  enough.enoughSide = 300;
  const Image8 quarter = loadImage8(p, enough);
  EXPECT_EQ(quarter.width, 400);  // 1/8 would be 200 < 300
  EXPECT_EQ(quarter.height, 300);
  const Image8 reference = boxDownsample(full, 400);
  ASSERT_EQ(reference.pixels.size(), quarter.pixels.size());
  double err = 0;
  for (size_t i = 0; i < quarter.pixels.size(); ++i) err += std::abs(int(quarter.pixels[i]) - int(reference.pixels[i]));
  EXPECT_LT(err / double(quarter.pixels.size()), 4.0);
  enough.enoughSide = 1000;
  EXPECT_EQ(loadImage8(p, enough).width, 1600) << "1/2 would be 800 < 1000";
  enough.enoughSide = 150;
  EXPECT_EQ(loadImage8(p, enough).width, 200);
}
