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

TEST(AtomicFile, ABatchIsRenamedTogetherOrNotAtAll) {
  const fs::path dir = fs::temp_directory_path() / ("facestyler_batch_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  writeFileAtomically(dir / "p.fdp", "old points");
  writeFileAtomically(dir / "p.fsp", "old project");
  {
    FileBatch batch;  // destroyed uncommitted: as if a later step had failed
    batch.write(dir / "p.fdp", [](const fs::path& tmp) { writeFileAtomically(tmp, "new points"); });
    EXPECT_THROW(batch.write(dir / "p.fsp", [](const fs::path&) { throw Error(ErrorKind::Io, "disk on fire"); }), Error);
  }
  EXPECT_EQ(readAll(dir / "p.fdp"), "old points");
  EXPECT_EQ(filesIn(dir), 2u) << "temporaries left behind";
  {
    FileBatch batch;  // a folder in the way of the last file: found before the first rename
    fs::create_directories(dir / "q.fsp");
    batch.write(dir / "p.fdp", [](const fs::path& tmp) { writeFileAtomically(tmp, "new points"); });
    batch.write(dir / "q.fsp", [](const fs::path& tmp) { writeFileAtomically(tmp, "new project"); });
    try {
      batch.commit();
      FAIL() << "a folder was written over";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("q.fsp: cannot write: a folder has this name"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(readAll(dir / "p.fdp"), "old points");
  fs::remove(dir / "q.fsp");
  FileBatch batch;
  batch.write(dir / "p.fdp", [](const fs::path& tmp) { writeFileAtomically(tmp, "new points"); });
  batch.write(dir / "p.fsp", [](const fs::path& tmp) { writeFileAtomically(tmp, "new project"); });
  batch.commit();
  EXPECT_EQ(readAll(dir / "p.fdp"), "new points");
  EXPECT_EQ(readAll(dir / "p.fsp"), "new project");
  EXPECT_EQ(filesIn(dir), 2u);
  fs::remove_all(dir);
}
