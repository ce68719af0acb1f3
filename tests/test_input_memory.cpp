// Memory follows an input's meaning, not its bytes: 60 MB text inputs that no
// format allows (a FAP line of millions of numbers, a project or hair file of
// nothing but brackets, an FDP line of a million fields) are refused at the
// line that breaks the format, and the parse never grows the process by more
// than 5x the input + 300 MB (each parse runs in a forked child, which reports
// the growth of its peak resident size). Images: the largest accepted (512 MiB
// as held, a turned phone photo among them) load within 1.5 GiB; a larger one
// is refused from its header, before any pixel costs memory; a huge JPEG of
// which less is enough decodes small.
#include "core/error.h"
#include "fap/fap_file.h"
#include "project/vrml.h"
#include "image/image_io.h"
#include "image_writers.h"
#include "project/project.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <string>

using namespace facestyler;

namespace {

constexpr size_t kInputBytes = 60u << 20;

struct ChildResult {
  long growthMiB = -1;
  std::string message;  // the Error's text ("" if none was thrown)
};

ChildResult parseInChild(const std::function<void()>& parse) {
  int fds[2];
  if (::pipe(fds) != 0) return {};
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    rusage before{}, after{};
    ::getrusage(RUSAGE_SELF, &before);
    std::string message;
    try {
      parse();
    } catch (const std::exception& e) {
      message = e.what();
    }
    ::getrusage(RUSAGE_SELF, &after);
    const long growth = (after.ru_maxrss - before.ru_maxrss) / 1024;  // ru_maxrss is in KiB
    message.resize(std::min<size_t>(message.size(), 400));
    const size_t n = message.size();
    (void)!::write(fds[1], &growth, sizeof growth);
    (void)!::write(fds[1], &n, sizeof n);
    (void)!::write(fds[1], message.data(), n);
    ::_exit(0);
  }
  ::close(fds[1]);
  ChildResult r;
  size_t n = 0;
  if (::read(fds[0], &r.growthMiB, sizeof r.growthMiB) == sizeof r.growthMiB &&
      ::read(fds[0], &n, sizeof n) == sizeof n) {
    r.message.resize(n);
    size_t got = 0;
    while (got < n) {
      const ssize_t k = ::read(fds[0], r.message.data() + got, n - got);
      if (k <= 0) break;
      got += size_t(k);
    }
  }
  ::close(fds[0]);
  ::waitpid(pid, nullptr, 0);
  return r;
}

std::string repeated(const std::string& unit, size_t bytes) {
  std::string s;
  s.reserve(bytes + unit.size());
  while (s.size() < bytes) s += unit;
  return s;
}

void expectBounded(const ChildResult& r, const std::string& mustSay) {
  const long limit = long(5 * (kInputBytes >> 20) + 300);
  ASSERT_GE(r.growthMiB, 0) << "the child did not report";
  EXPECT_LE(r.growthMiB, limit) << "grew " << r.growthMiB << " MiB for a " << (kInputBytes >> 20) << " MB input";
  EXPECT_NE(r.message.find(mustSay), std::string::npos) << r.message;
  std::printf("%s -> +%ld MiB: %s\n", mustSay.c_str(), r.growthMiB, r.message.c_str());
}

}  // namespace

TEST(InputMemory, AFapLineOfMillionsOfNumbers) {
  std::string text = "2.1 big 25 1\n" + repeated("1 ", 136) + "\n";
  text += repeated("1 ", kInputBytes);
  expectBounded(parseInChild([&] { parseFap(text, "big.fap"); }), "big.fap:3: more than 80 fields on one line");
}

TEST(InputMemory, AProjectOfBraces) {
  const std::string text = "FaceStyler 1.0\nView \"front\" = " + repeated("{", kInputBytes);
  expectBounded(parseInChild([&] { parseFsp(text, "braces.fsp"); }), "braces.fsp:");
}

TEST(InputMemory, AHairFileOfBrackets) {
  const std::string text = "#VRML V2.0 utf8\n" + repeated("[", kInputBytes);
  expectBounded(parseInChild([&] { parseHairVrml(text, "brackets.wrl"); }), "brackets.wrl:");
}

TEST(InputMemory, AnFdpLineOfAMillionFields) {
  const std::string text = "FDP 1.0\n9.3 " + repeated("0.5 ", kInputBytes);
  expectBounded(parseInChild([&] { parseFdpFile(text, "wide.fdp"); }), "wide.fdp:2: more than 8 fields on one line");
}

namespace {

constexpr long kImagePeakMiB = 1536;  // the bound for any accepted image

std::filesystem::path imageDir() {
  auto dir = std::filesystem::temp_directory_path() / ("facestyler_imagemem_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// Loads `path` in a child; the result's sides, or the error, in the message.
ChildResult loadInChild(const std::filesystem::path& path, const ImageLimits& limits = {}) {
  return parseInChild([&] {
    const Image8 image = loadImage8(path, limits);
    throw std::runtime_error("loaded " + std::to_string(image.width) + "x" + std::to_string(image.height));
  });
}

}  // namespace

// 11585 x 11585 (134 megapixels: 512 MiB as RGBA, the budget) taken sideways
// (Exif orientation 6): decoded, turned upright, within 1.5 GiB.
TEST(InputMemory, TheLargestAcceptedPhotoTurnedUpright) {
  const auto p = imageDir() / "sideways.jpg";
  ASSERT_TRUE(test_images::writeGreyJpeg(p, 11585, 11585, test_images::exifBlock(6, 28)));
  const ChildResult r = loadInChild(p);
  std::filesystem::remove(p);
  ASSERT_GE(r.growthMiB, 0);
  EXPECT_EQ(r.message, "loaded 11585x11585");
  EXPECT_GE(r.growthMiB, 512) << "the image was not held (a vacuous bound)";
  EXPECT_LE(r.growthMiB, kImagePeakMiB);
  std::printf("11585x11585 sideways JPEG -> +%ld MiB\n", r.growthMiB);
}

// A PNG at the budget (16384 x 8192) loads within 1.5 GiB; one of 16384 x 16384
// (1 GiB as RGBA) is refused from its header, costing next to nothing.
TEST(InputMemory, APngAtTheBudgetLoadsAndOneBeyondIsRefusedFromItsHeader) {
  const auto at = imageDir() / "at_budget.png";
  ASSERT_TRUE(test_images::writeGreyPng(at, 16384, 8192));
  const ChildResult ok = loadInChild(at);
  std::filesystem::remove(at);
  EXPECT_EQ(ok.message, "loaded 16384x8192");
  EXPECT_LE(ok.growthMiB, kImagePeakMiB);

  const auto beyond = imageDir() / "beyond.png";
  ASSERT_TRUE(test_images::writeGreyPng(beyond, 16384, 16384));
  const ChildResult refused = loadInChild(beyond);
  std::filesystem::remove(beyond);
  EXPECT_NE(refused.message.find("beyond.png"), std::string::npos) << refused.message;
  EXPECT_NE(refused.message.find("1024 MiB, more than 512 MiB"), std::string::npos) << refused.message;
  EXPECT_LE(refused.growthMiB, 32);
  std::printf("16384x8192 PNG -> +%ld MiB; 16384x16384 refused -> +%ld MiB\n", ok.growthMiB, refused.growthMiB);
}

// 16384 x 16384 is over the budget whole, but a photo of which 2048 pixels are
// enough decodes at 1/8 in the DCT and is accepted.
TEST(InputMemory, AHugeJpegOfWhichLessIsEnoughDecodesSmall) {
  const auto p = imageDir() / "huge.jpg";
  ASSERT_TRUE(test_images::writeGreyJpeg(p, 16384, 16384));
  ImageLimits enough;
  enough.enoughSide = 2048;
  const ChildResult small = loadInChild(p, enough);
  const ChildResult whole = loadInChild(p);
  std::filesystem::remove(p);
  EXPECT_EQ(small.message, "loaded 2048x2048");
  EXPECT_LE(small.growthMiB, 64);
  EXPECT_NE(whole.message.find("more than 512 MiB"), std::string::npos) << whole.message;
}
