#include "golden.h"

#include "core/error.h"
#include "gpu_test.h"
#include "image/image_io.h"

#include <cstdlib>

namespace facestyler::test {

::testing::AssertionResult matchesGoldenFile(const Image8& actual, const std::string& name) {
  const auto golden = goldenDir() / (name + ".png");
  const char* update = std::getenv("FACESTYLER_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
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
  return ::testing::AssertionFailure()
         << name << ": " << (c.sameSize ? "" : "size differs; ") << c.fractionWithinTolerance * 100.0
         << "% of pixels within " << kGoldenTolerance << "/255 (need " << kGoldenFraction * 100.0
         << "%), max difference " << c.maxChannelDifference << "; actual and diff written to " << artifactDir();
}

}  // namespace facestyler::test
