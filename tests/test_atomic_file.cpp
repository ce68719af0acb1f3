#include "core/atomic_file.h"
#include "core/error.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace facestyler;
namespace fs = std::filesystem;

namespace {
std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}
size_t filesIn(const fs::path& dir) {
  return size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}
}  // namespace

TEST(AtomicFile, WritesAndReplaces) {
  const fs::path dir = fs::temp_directory_path() / ("facestyler_atomic_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  writeFileAtomically(dir / "a.txt", "first");
  writeFileAtomically(dir / "a.txt", "second");
  EXPECT_EQ(readAll(dir / "a.txt"), "second");
  EXPECT_EQ(filesIn(dir), 1u);
}

TEST(AtomicFile, FailureKeepsOldContentsAndLeavesNoTemporary) {
  const fs::path dir = fs::temp_directory_path() / ("facestyler_atomic_fail_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  writeFileAtomically(dir / "b.txt", "good");
  EXPECT_THROW(writeAtomically(dir / "b.txt",
                               [](const fs::path& tmp) {
                                 std::ofstream(tmp) << "half writ";
                                 throw Error(ErrorKind::Io, "disk on fire");
                               }),
               Error);
  EXPECT_EQ(readAll(dir / "b.txt"), "good");
  EXPECT_EQ(filesIn(dir), 1u);
}

TEST(AtomicFile, TemporaryKeepsExtensionForFormatDetection) {
  EXPECT_EQ(temporaryPathFor("/x/face.ppm").extension(), ".ppm");
  EXPECT_EQ(temporaryPathFor("/x/face.ppm").parent_path(), fs::path("/x"));
}

TEST(AtomicFile, UnwritableDirectoryIsAnIoError) {
  try {
    writeFileAtomically("/nonexistent-dir/out.txt", "x");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Io);
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/out.txt"), std::string::npos);
  }
}
