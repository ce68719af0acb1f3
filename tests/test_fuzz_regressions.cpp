// The fuzz properties (tests/fuzz/properties.h) on every seed of every fuzz
// target and on every input the fuzzer has found a bug with
// (tests/fuzz/regressions/<target>/): these run in the ordinary build, so a
// fixed finding stays fixed without clang or libFuzzer.
#include "core/error.h"
#include "fuzz/properties.h"
#include "project/vrml.h"
#include "mesh/triangle_mesh.h"
#include "project/project.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

namespace fs = std::filesystem;
using namespace facestyler;

namespace {

std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::uint8_t> bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void checkAll(const fuzz::Property& property, const std::vector<fs::path>& files) {
  for (const fs::path& file : files) {
    const std::vector<std::uint8_t> bytes = bytesOf(file);
    try {
      property.check(bytes);
    } catch (const fuzz::PropertyBroken& e) {
      ADD_FAILURE() << file << ": " << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << file << ": an exception other than facestyler::Error: " << e.what();
    }
  }
}

}  // namespace

TEST(FuzzSeeds, EveryTargetHasSeedsAndEachKeepsItsProperty) {
  for (const fuzz::Property& p : fuzz::properties()) {
    const auto seeds = filesIn(fs::path(FACESTYLER_FUZZ_DIR) / "corpus" / p.name);
    EXPECT_GE(seeds.size(), 2u) << p.name;
    checkAll(p, seeds);
  }
}

TEST(FuzzRegressions, EveryFindingStaysFixed) {
  size_t count = 0;
  for (const fuzz::Property& p : fuzz::properties()) {
    const auto found = filesIn(fs::path(FACESTYLER_FUZZ_DIR) / "regressions" / p.name);
    count += found.size();
    checkAll(p, found);
  }
  EXPECT_GT(count, 0u);  // the folder is read (a wrong path would pass vacuously)
}

// The first finding (tests/fuzz/regressions/fsp/float_out_of_range.fsp): a
// number beyond a float's range was read as infinity (undefined behaviour),
// and the project written back could not be read. Now refused where it stands.
TEST(FuzzRegressions, ANumberBeyondAFloatIsRefusedWithItsLine) {
  const std::string text = "FaceStyler 1.0\nView \"a\" = {\n fdp = \"x.fdp\"\n imageRotate = -1e300\n}\n";
  try {
    parseFsp(text, "p.fsp");
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("p.fsp:4:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("beyond a float"), std::string::npos) << e.what();
  }
  EXPECT_THROW(fuzz::property("nothing"), std::invalid_argument);
}

// tests/fuzz/regressions/vrml/huge_coord_index.wrl: a coordIndex of 5.6e20 was
// converted to an integer (undefined behaviour, found by UBSan under the fuzzer).
TEST(FuzzRegressions, AHugeCoordIndexIsRefusedWithItsLine) {
  std::string text = formatHairVrml({makeQuad(1.0f, 1.0f), "hair.png"});
  const size_t at = text.find("coordIndex [");
  ASSERT_NE(at, std::string::npos);
  const size_t first = text.find_first_of("0123456789", at);
  text.replace(first, 1, "555555555555555555555");
  const int line = 1 + int(std::count(text.begin(), text.begin() + long(first), '\n'));
  try {
    parseHairVrml(text, "hair.wrl");
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("hair.wrl:" + std::to_string(line) + ": coordIndex entry out of range"),
              std::string::npos)
        << e.what();
  }
}
