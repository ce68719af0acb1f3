// facestyler_golden_check ACTUAL.png NAME: the golden-image check of the GPU
// tests (golden.h: 2/255 on 99.9% of pixels, actual and diff written on
// failure, FACESTYLER_UPDATE_GOLDEN=1 approves) for images other programs made
// (the editor's scripted screenshot). Exit 0 when it matches.
#include "golden.h"
#include "gpu_test.h"

#include "core/error.h"
#include "image/image_io.h"

#include <cstdio>

namespace facestyler::test {
std::filesystem::path artifactDir() { return FACESTYLER_ARTIFACT_DIR; }
std::filesystem::path goldenDir() { return FACESTYLER_GOLDEN_DIR; }
}  // namespace facestyler::test

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: facestyler_golden_check ACTUAL.png GOLDEN_NAME\n");
    return 2;
  }
  try {
    const ::testing::AssertionResult r = facestyler::test::matchesGoldenFile(facestyler::loadImage8(argv[1]), argv[2]);
    std::printf("%s: %s\n", argv[2], r ? "matches its golden image" : r.message());
    if (r && r.message()[0]) std::printf("%s\n", r.message());
    return r ? 0 : 1;
  } catch (const facestyler::Error& e) {
    std::fprintf(stderr, "facestyler_golden_check: %s\n", e.what());
    return 1;
  }
}
