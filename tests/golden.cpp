#include "golden.h"

#include "core/error.h"
#include "gpu_test.h"
#include "image/image_io.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>

namespace facestyler::test {

namespace {
std::string& goldenDevice() {
  static std::string device = "llvmpipe";  // golden_check's images come from the programs run on lavapipe
  return device;
}
}  // namespace

void setGoldenDevice(const std::string& deviceName) { goldenDevice() = deviceName; }

std::string goldenDriver(const std::string& deviceName) {
  std::string key;
  for (char c : deviceName) {
    if (std::isspace(static_cast<unsigned char>(c))) break;
    if (std::isalnum(static_cast<unsigned char>(c))) key += char(std::tolower(static_cast<unsigned char>(c)));
  }
  return key.empty() ? "unknown" : key;
}

::testing::AssertionResult matchesGoldenFile(const Image8& actual, const std::string& name) {
  const std::string driver = goldenDriver(goldenDevice());
  const std::filesystem::path set = driver == "llvmpipe" ? goldenDir() : goldenDir() / driver;
  const auto golden = set / (name + ".png");
  const char* update = std::getenv("FACESTYLER_UPDATE_GOLDEN");
  const bool updating = update && std::string(update) == "1";
  if (!updating && !std::filesystem::is_directory(set)) {
    const std::string why = "golden " + name + " not compared: the images are " + goldenDevice() +
                            "'s and there is no golden set for " + driver + " (" + set.string() +
                            "; the checked-in set is llvmpipe's; FACESTYLER_UPDATE_GOLDEN=1 makes one)";
    std::printf("%s\n", why.c_str());
    ::testing::Test::RecordProperty("golden_" + name, why);
    return ::testing::AssertionSuccess() << why;
  }
  if (updating) {
    std::filesystem::create_directories(set);
    saveImage(golden, actual);
    return ::testing::AssertionSuccess() << "golden updated: " << golden;
  }
  Image8 expected;
  try {
    expected = loadImage8(golden);
  } catch (const Error& e) {
    saveImage(artifactDir() / (name + ".actual.png"), actual);
    return ::testing::AssertionFailure() << "cannot load golden: " << e.what();
  }
  const ImageComparison c = compareImages(actual, expected, kGoldenTolerance);
  if (matchesGolden(c, kGoldenFraction)) return ::testing::AssertionSuccess();
  saveImage(artifactDir() / (name + ".actual.png"), actual);
  if (c.sameSize) saveImage(artifactDir() / (name + ".diff.png"), c.diff);
  return ::testing::AssertionFailure() << name << ": " << (c.sameSize ? "" : "size differs; ")
                                       << c.fractionWithinTolerance * 100.0 << "% of pixels within " << kGoldenTolerance
                                       << "/255 (need " << kGoldenFraction * 100.0 << "%), max difference "
                                       << c.maxChannelDifference << "; actual and diff written to " << artifactDir();
}

}  // namespace facestyler::test
