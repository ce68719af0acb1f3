// The PNG path (libpng directly) against OpenImageIO's reader (through the
// image module) as the oracle, on every PNG colour type and depth; and its
// errors. Test PNGs are written with libpng's own low-level writer.
#include "core/error.h"
#include "expect_error.h"
#include "image/image_io.h"
#include "image/internal/oiio_module.h"
#include "image/png_codec.h"

#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace facestyler;
namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
  fs::path dir = fs::temp_directory_path() / ("facestyler_png_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

struct Variant {
  const char* name;
  int colour;  // PNG_COLOR_TYPE_*
  int depth;
  bool trns = false;
  bool interlaced = false;
};

// Deterministic samples for a variant; every value within its depth.
int sampleAt(int x, int y, int c, int depth) {
  const int max = (1 << depth) - 1;
  return ((x * 37 + y * 91 + c * 53) * 2654435761u >> 7) % (max + 1);
}

bool writeRows(png_structp png, png_infop info, const Variant& v, int w, int h, png_bytepp rows, std::FILE* f) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, f);
  png_set_IHDR(png, info, png_uint_32(w), png_uint_32(h), v.depth, v.colour,
               v.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_color palette[16];
  png_byte alphas[16];
  if (v.colour == PNG_COLOR_TYPE_PALETTE) {
    for (int i = 0; i < 16; ++i) {
      palette[i] = {png_byte(i * 16), png_byte(255 - i * 11), png_byte(i * 7)};
      alphas[i] = png_byte(255 - i * 15);
    }
    png_set_PLTE(png, info, palette, 16);
    if (v.trns) png_set_tRNS(png, info, alphas, 16, nullptr);
  } else if (v.trns) {
    png_color_16 key{};
    key.gray = png_uint_16(sampleAt(0, 0, 0, v.depth));
    key.red = png_uint_16(sampleAt(0, 0, 0, v.depth));
    key.green = png_uint_16(sampleAt(0, 0, 1, v.depth));
    key.blue = png_uint_16(sampleAt(0, 0, 2, v.depth));
    png_set_tRNS(png, info, nullptr, 0, &key);
  }
  png_set_gAMA(png, info, 1.0 / 1.8);  // a gamma other than sRGB's: values must come back as stored
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

void writeVariant(const fs::path& path, const Variant& v, int w, int h) {
  const int channels = v.colour == PNG_COLOR_TYPE_GRAY         ? 1
                       : v.colour == PNG_COLOR_TYPE_GRAY_ALPHA ? 2
                       : v.colour == PNG_COLOR_TYPE_RGB        ? 3
                       : v.colour == PNG_COLOR_TYPE_RGB_ALPHA  ? 4
                                                               : 1;
  const size_t rowBits = size_t(w) * size_t(channels) * size_t(v.depth);
  std::vector<std::vector<png_byte>> data(size_t(h), std::vector<png_byte>((rowBits + 7) / 8, 0));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) {
        const int value = v.colour == PNG_COLOR_TYPE_PALETTE ? sampleAt(x, y, 0, 4) : sampleAt(x, y, c, v.depth);
        const size_t bit = (size_t(x) * size_t(channels) + size_t(c)) * size_t(v.depth);
        png_byte* row = data[size_t(y)].data();
        if (v.depth == 16) {
          row[bit / 8] = png_byte(value >> 8);
          row[bit / 8 + 1] = png_byte(value & 255);
        } else if (v.depth == 8) {
          row[bit / 8] = png_byte(value);
        } else {
          row[bit / 8] |= png_byte(value << (8 - v.depth - int(bit % 8)));
        }
      }
  std::vector<png_bytep> rows;
  rows.reserve(data.size());
  for (auto& r : data) rows.push_back(r.data());
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  const bool ok = writeRows(png, info, v, w, h, rows.data(), f);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
  ASSERT_TRUE(ok) << v.name;
}

template <typename T>
Image<T> oracle(const fs::path& path) {
  Image<T> image;
  oiio::Failure failure;
  const oiio::Api& api = oiio::api(path.string());
  bool ok = false;
  ImageInfo info;
  if constexpr (std::is_same_v<T, float>) ok = api.loadF({path.string(), {}}, ImageLimits{}, image, info, failure);
  else
    ok = api.load8({path.string(), {}}, ImageLimits{}, image, info, failure);
  EXPECT_TRUE(ok) << failure.message;
  return image;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

}  // namespace

class PngVariant : public ::testing::TestWithParam<Variant> {};

// Every colour type and depth decodes as OpenImageIO decodes it: values as
// stored (no gamma), grey and palette expanded, tRNS as alpha; 16-bit exact on
// the float path and within one step on the 8-bit path.
TEST_P(PngVariant, DecodesAsOpenImageIoDoes) {
  const Variant v = GetParam();
  const fs::path p = tempDir() / (std::string(v.name) + ".png");
  writeVariant(p, v, 23, 17);
  const Image8 mine8 = loadImage8(p);
  const Image8 theirs8 = oracle<std::uint8_t>(p);
  ASSERT_EQ(mine8.width, 23);
  ASSERT_EQ(mine8.height, 17);
  ASSERT_EQ(theirs8.width, 23);
  ASSERT_EQ(theirs8.pixels.size(), mine8.pixels.size());
  int worst8 = 0;
  for (size_t i = 0; i < mine8.pixels.size(); ++i)
    worst8 = std::max(worst8, std::abs(int(mine8.pixels[i]) - int(theirs8.pixels[i])));
  EXPECT_LE(worst8, v.depth == 16 ? 1 : 0) << v.name;

  const ImageF mineF = loadImageF(p);
  const ImageF theirsF = oracle<float>(p);
  ASSERT_EQ(theirsF.pixels.size(), mineF.pixels.size());
  float worstF = 0;
  for (size_t i = 0; i < mineF.pixels.size(); ++i)
    worstF = std::max(worstF, std::abs(mineF.pixels[i] - theirsF.pixels[i]));
  EXPECT_LE(worstF, 1e-6f) << v.name;

  // The pixels are not all alike (the comparison could fail).
  EXPECT_NE(mine8.at(1, 1)[0], mine8.at(2, 1)[0]) << v.name;
  const ImageInfo info = probeImage(p);
  EXPECT_EQ(info.width, 23);
  EXPECT_EQ(info.height, 17);
}

INSTANTIATE_TEST_SUITE_P(
    AllColourTypes, PngVariant,
    ::testing::Values(Variant{"grey1", PNG_COLOR_TYPE_GRAY, 1}, Variant{"grey2", PNG_COLOR_TYPE_GRAY, 2},
                      Variant{"grey4", PNG_COLOR_TYPE_GRAY, 4}, Variant{"grey8", PNG_COLOR_TYPE_GRAY, 8},
                      Variant{"grey16", PNG_COLOR_TYPE_GRAY, 16}, Variant{"grey8_trns", PNG_COLOR_TYPE_GRAY, 8, true},
                      Variant{"grey_alpha8", PNG_COLOR_TYPE_GRAY_ALPHA, 8},
                      Variant{"grey_alpha16", PNG_COLOR_TYPE_GRAY_ALPHA, 16}, Variant{"rgb8", PNG_COLOR_TYPE_RGB, 8},
                      Variant{"rgb16", PNG_COLOR_TYPE_RGB, 16}, Variant{"rgb8_trns", PNG_COLOR_TYPE_RGB, 8, true},
                      Variant{"rgba8", PNG_COLOR_TYPE_RGB_ALPHA, 8}, Variant{"rgba16", PNG_COLOR_TYPE_RGB_ALPHA, 16},
                      Variant{"palette4", PNG_COLOR_TYPE_PALETTE, 4},
                      Variant{"palette8_trns", PNG_COLOR_TYPE_PALETTE, 8, true},
                      Variant{"rgba8_interlaced", PNG_COLOR_TYPE_RGB_ALPHA, 8, false, true},
                      Variant{"grey2_interlaced", PNG_COLOR_TYPE_GRAY, 2, false, true}),
    [](const ::testing::TestParamInfo<Variant>& i) { return std::string(i.param.name); });

TEST(PngCodec, EncodedFilesReadBackExactlyThroughBothReaders) {
  Image8 img(41, 29);
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = std::uint8_t((i * 7919) % 251);
  for (const bool alpha : {true, false}) {
    const std::vector<std::byte> bytes = encodePng(img, alpha, 3);
    ASSERT_TRUE(hasPngSignature(bytes));
    const fs::path p = tempDir() / (alpha ? "enc_rgba.png" : "enc_rgb.png");
    std::ofstream(p, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    const Image8 theirs = oracle<std::uint8_t>(p);
    const Image8 mine = decodeImage8(bytes, p.string());
    ASSERT_EQ(theirs.pixels.size(), img.pixels.size());
    for (size_t i = 0; i < img.pixels.size(); ++i) {
      const std::uint8_t expected = (!alpha && i % 4 == 3) ? 255 : img.pixels[i];
      ASSERT_EQ(theirs.pixels[i], expected) << i;
      ASSERT_EQ(mine.pixels[i], expected) << i;
    }
  }
}

TEST(PngCodec, ACorruptedChunkIsAFormatErrorNamingTheFile) {
  Image8 img(64, 64, 90);
  const std::vector<std::byte> good = encodePng(img, true, 1);
  std::vector<std::byte> bad = good;
  bad[bad.size() / 2] ^= std::byte{0x5a};  // inside IDAT: its CRC no longer matches
  std::string msg;
  EXPECT_EQ(errorKindOf([&] { decodeImage8(bad, "damaged.png"); }, &msg), ErrorKind::Format);
  EXPECT_NE(msg.find("damaged.png"), std::string::npos) << msg;
  const std::vector<std::byte> cut(good.begin(), good.end() - 12);  // no IEND
  EXPECT_EQ(errorKindOf([&] { decodeImage8(cut, "cut.png"); }, &msg), ErrorKind::Format);
  EXPECT_NE(msg.find("cut.png"), std::string::npos) << msg;
}

TEST(PngCodec, AHugeHeaderIsRefusedBeforeDecoding) {
  Image8 img(4, 4, 1);
  std::vector<std::byte> bytes = encodePng(img, true, 1);
  // IHDR's width at bytes 16..19 to 20000, and its CRC made right again.
  const unsigned width = 20000;
  for (size_t i = 0; i < 4; ++i) bytes[16 + i] = std::byte(width >> (24 - 8 * i));
  const unsigned long crc = ::crc32(0, reinterpret_cast<const Bytef*>(bytes.data() + 12), 17);
  for (size_t i = 0; i < 4; ++i) bytes[29 + i] = std::byte(crc >> (24 - 8 * i));
  std::string msg;
  EXPECT_EQ(errorKindOf([&] { decodeImage8(bytes, "wide.png"); }, &msg), ErrorKind::Limit);
  EXPECT_NE(msg.find("20000x4"), std::string::npos) << msg;
  const fs::path p = tempDir() / "wide.png";
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  EXPECT_EQ(errorKindOf([&] { probeImage(p); }), ErrorKind::Limit);
}

TEST(PngCodec, APngNamedJpgIsReadByItsContents) {
  Image8 img(5, 3, 200);
  const std::vector<std::byte> bytes = encodePng(img, true, 1);
  const fs::path p = tempDir() / "actually_png.jpg";
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  const Image8 back = loadImage8(p);
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.pixels, img.pixels);
  EXPECT_EQ(readAll(p).size(), bytes.size());
}
