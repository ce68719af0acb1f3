#include "core/error.h"
#include "core/internal/filesystem_error.h"
#include "expect_error.h"
#include "image/image_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <sys/stat.h>

using namespace facestyler;
namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
  fs::path dir = fs::temp_directory_path() / ("facestyler_io_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

Image8 gradient(int w, int h) {
  Image8 img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = img.at(x, y);
      p[0] = uint8_t(x * 255 / (w - 1));
      p[1] = uint8_t(y * 255 / (h - 1));
      p[2] = uint8_t((x + y) % 256);
      p[3] = 255;
    }
  return img;
}

void writeBytes(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

}  // namespace

class LosslessFormat : public ::testing::TestWithParam<const char*> {};

TEST_P(LosslessFormat, RoundTripsExactly) {
  const Image8 img = gradient(37, 23);
  const fs::path p = tempDir() / (std::string("roundtrip.") + GetParam());
  saveImage(p, img);
  const Image8 back = loadImage8(p);
  ASSERT_EQ(back.width, img.width);
  ASSERT_EQ(back.height, img.height);
  EXPECT_EQ(back.pixels, img.pixels);
}

INSTANTIATE_TEST_SUITE_P(Formats, LosslessFormat, ::testing::Values("png", "ppm", "tif", "tga", "bmp", "sgi"));

// Formats a phone or a web page hands over (WebP, HEIF/HEIC, AVIF, GIF), lossy or
// palette-reduced: each loads through OpenImageIO's module at its size, close to
// what was written (GIF: 256 colours).
class LossyFormat : public ::testing::TestWithParam<const char*> {};

TEST_P(LossyFormat, LoadsCloseToWhatWasWritten) {
  const Image8 img = gradient(37, 23);
  const fs::path p = tempDir() / (std::string("lossy.") + GetParam());
  saveImage(p, img);
  const Image8 back = loadImage8(p);
  ASSERT_EQ(back.width, img.width);
  ASSERT_EQ(back.height, img.height);
  double sum = 0.0;
  int worst = 0;
  for (size_t i = 0; i < img.pixels.size(); ++i) {
    const int d = std::abs(int(back.pixels[i]) - int(img.pixels[i]));
    sum += d;
    worst = std::max(worst, d);
  }
  EXPECT_LE(sum / double(img.pixels.size()), 6.0) << GetParam();
  EXPECT_LE(worst, 48) << GetParam();
  EXPECT_EQ(probeImage(p).width, 37);
}

INSTANTIATE_TEST_SUITE_P(Formats, LossyFormat, ::testing::Values("webp", "avif", "gif"));

// HEIC, as an iPhone writes it: read from a file made once (tests/data/README.md),
// so the suite does not run the HEVC encoder.
TEST(ImageIo, HeicLoadsCloseToTheGradientItWasMadeFrom) {
  const fs::path p = fs::path(FACESTYLER_TEST_DATA_DIR) / "images" / "gradient_37x23.heic";
  const Image8 img = gradient(37, 23);
  const Image8 back = loadImage8(p);
  ASSERT_EQ(back.width, 37);
  ASSERT_EQ(back.height, 23);
  double sum = 0.0;
  for (size_t i = 0; i < img.pixels.size(); ++i) sum += std::abs(int(back.pixels[i]) - int(img.pixels[i]));
  EXPECT_LE(sum / double(img.pixels.size()), 6.0);
}

// A file that is not what its name says, or of no format read here, is an
// error naming it and saying what is wrong, for every format's reader.
TEST(ImageIo, NotAnImageIsAClearErrorForEveryFormat) {
  for (const char* ext : {"png", "jpg", "tif", "bmp", "tga", "ppm", "webp", "heic", "gif", "exr", "psd"}) {
    const fs::path p = tempDir() / (std::string("notes.") + ext);
    writeBytes(p, "just some text, not an image\n");
    std::string msg;
    EXPECT_EQ(errorKindOf([&] { loadImage8(p); }, &msg), ErrorKind::Format) << ext;
    EXPECT_NE(msg.find(p.string() + ": "), std::string::npos) << msg;
    EXPECT_NE(msg.find("image"), std::string::npos) << msg;
  }
  const fs::path unknown = tempDir() / "notes.xyz";
  writeBytes(unknown, "just some text, not an image\n");
  std::string msg;
  EXPECT_EQ(errorKindOf([&] { loadImage8(unknown); }, &msg), ErrorKind::Format);
  EXPECT_NE(msg.find(unknown.string() + ": unsupported image format"), std::string::npos) << msg;
}

TEST(ImageIo, JpegRoundTripIsClose) {
  const Image8 img = gradient(64, 48);
  const fs::path p = tempDir() / "roundtrip.jpg";
  saveImage(p, img);
  const Image8 back = loadImage8(p);
  ASSERT_EQ(back.width, 64);
  double err = 0;
  for (size_t i = 0; i < img.pixels.size(); ++i) err += std::abs(int(img.pixels[i]) - int(back.pixels[i]));
  EXPECT_LT(err / double(img.pixels.size()), 6.0);
}

TEST(ImageIo, FloatPathKeepsValuesAboveOne) {
  ImageF img(8, 4, 0.0f);
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = float(i) * 0.25f;
  const fs::path p = tempDir() / "roundtrip.exr";
  saveImage(p, img);
  const ImageF back = loadImageF(p);
  ASSERT_EQ(back.width, 8);
  for (size_t i = 0; i < img.pixels.size(); ++i)
    EXPECT_NEAR(back.pixels[i], img.pixels[i], 1e-2f * img.pixels[i] + 1e-3f);
}

TEST(ImageIo, GrayscaleExpandsToRgba) {
  const fs::path p = tempDir() / "gray.pgm";
  writeBytes(p, std::string("P5\n2 1\n255\n") + char(10) + char(200));
  const Image8 img = loadImage8(p);
  ASSERT_EQ(img.width, 2);
  EXPECT_EQ(img.at(1, 0)[0], 200);
  EXPECT_EQ(img.at(1, 0)[2], 200);
  EXPECT_EQ(img.at(1, 0)[3], 255);
}

TEST(ImageIo, MissingFileNamesTheFile) {
  std::string msg;
  EXPECT_EQ(errorKindOf([] { loadImage8("/nonexistent/photo.jpg"); }, &msg), ErrorKind::Io);
  EXPECT_NE(msg.find("/nonexistent/photo.jpg"), std::string::npos) << msg;
}

TEST(ImageIo, CorruptFileIsAFormatError) {
  const fs::path p = tempDir() / "corrupt.png";
  writeBytes(p, "this is not a png at all");
  std::string msg;
  EXPECT_EQ(errorKindOf([&] { loadImage8(p); }, &msg), ErrorKind::Format);
  EXPECT_NE(msg.find("corrupt.png"), std::string::npos) << msg;
}

TEST(ImageIo, TruncatedPngIsAnError) {
  const fs::path good = tempDir() / "full.png";
  saveImage(good, gradient(200, 200));
  std::ifstream in(good, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const fs::path p = tempDir() / "truncated.png";
  writeBytes(p, bytes.substr(0, bytes.size() / 2));
  std::string msg;
  const ErrorKind kind = errorKindOf([&] { loadImage8(p); }, &msg);
  EXPECT_EQ(kind, ErrorKind::Format);
  EXPECT_NE(msg.find("truncated.png"), std::string::npos) << msg;
}

TEST(ImageIo, TooWideIsRefusedBeforeDecoding) {
  const fs::path p = tempDir() / "wide.ppm";
  writeBytes(p, "P6\n16385 1\n255\n");  // header only: pixels are never read
  std::string msg;
  EXPECT_EQ(errorKindOf([&] { probeImage(p); }, &msg), ErrorKind::Limit);
  EXPECT_NE(msg.find("16384"), std::string::npos) << msg;
  EXPECT_EQ(errorKindOf([&] { loadImage8(p); }), ErrorKind::Limit);
}

TEST(ImageIo, MoreThanTheBudgetDecodedIsRefused) {
  const fs::path p = tempDir() / "huge.ppm";
  writeBytes(p, "P6\n16000 16000\n65535\n");  // 16000*16000*3*2 bytes = 1.43 GiB
  std::string msg;
  EXPECT_EQ(errorKindOf([&] { loadImage8(p); }, &msg), ErrorKind::Limit);
  EXPECT_NE(msg.find("1464 MiB, more than 512 MiB"), std::string::npos) << msg;
  // 12000 x 12000 8-bit grey is 137 MiB in the file's type, 549 MiB as RGBA: refused too.
  const fs::path grey = tempDir() / "big_grey.pgm";
  writeBytes(grey, "P5\n12000 12000\n255\n");
  EXPECT_EQ(errorKindOf([&] { loadImage8(grey); }, &msg), ErrorKind::Limit);
  EXPECT_NE(msg.find("549 MiB, more than 512 MiB"), std::string::npos) << msg;
}

TEST(ImageIo, ProbeReportsHeader) {
  const fs::path p = tempDir() / "probe.png";
  saveImage(p, gradient(31, 17));
  const ImageInfo info = probeImage(p);
  EXPECT_EQ(info.width, 31);
  EXPECT_EQ(info.height, 17);
  EXPECT_GE(info.channels, 3);
}

TEST(ImageIo, FailedSaveKeepsThePreviousFile) {
  const fs::path p = tempDir() / "keep.png";
  saveImage(p, gradient(10, 10));
  const auto before = fs::file_size(p);
  EXPECT_THROW(saveImage(p, Image8{}), Error);  // empty image: refused
  EXPECT_EQ(fs::file_size(p), before);
  EXPECT_EQ(loadImage8(p).width, 10);
}

// A FIFO would block an open for reading forever and a device never ends:
// both are refused before anything opens them.
TEST(ImageIo, FifosAndDevicesAreRefusedWithoutOpening) {
  const fs::path fifo = tempDir() / "photo_fifo.jpg";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string msg;
  EXPECT_EQ(errorKindOf([&] { loadImage8(fifo); }, &msg), ErrorKind::Io);
  EXPECT_NE(msg.find("photo_fifo.jpg: is not a regular file (a FIFO, device or socket)"), std::string::npos) << msg;
  EXPECT_EQ(errorKindOf([&] { probeImage(fifo); }), ErrorKind::Io);
  EXPECT_EQ(errorKindOf([&] { readImageFile(fifo); }), ErrorKind::Io);
  EXPECT_EQ(errorKindOf([&] { loadImage8("/dev/zero"); }, &msg), ErrorKind::Io);
  EXPECT_NE(msg.find("/dev/zero: is not a regular file"), std::string::npos) << msg;
  fs::remove(fifo);
}

// A loop of symbolic links is named for what it is, not "no such file"; and
// a filesystem_error the library throws anywhere becomes an Io Error naming
// the path, as the programs print it.
TEST(ImageIo, ALoopOfLinksIsNamedAndFilesystemErrorsNameTheirPath) {
  const fs::path loop = tempDir() / "loop.jpg";
  fs::remove(loop);
  fs::create_symlink(loop.filename(), loop);
  std::string msg;
  EXPECT_EQ(errorKindOf([&] { loadImage8(loop); }, &msg), ErrorKind::Io);
  EXPECT_EQ(msg, loop.string() + ": cannot be read: Too many levels of symbolic links");
  try {
    (void)fs::canonical(loop);
    ADD_FAILURE() << "canonical() resolved a loop";
  } catch (const fs::filesystem_error& e) {
    const Error named = fileSystemError(e);
    EXPECT_EQ(named.kind(), ErrorKind::Io);
    EXPECT_EQ(std::string(named.what()), loop.string() + ": Too many levels of symbolic links");
  }
  fs::remove(loop);
}
