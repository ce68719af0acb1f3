// The generic head's cache: what comes back from it is the derived head, field
// by field; a damaged, truncated or foreign file is refused with the reason
// and the head derived again; an unusable folder is a note.
#include "core/cache_dir.h"
#include "core/error.h"
#include "expect_error.h"
#include "head/head_cache.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

using namespace facestyler;
namespace fs = std::filesystem;

namespace {

const GenericHead& derived() {
  static const GenericHead head = loadMakeHumanHead();
  return head;
}

template <typename T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expectSameHead(const GenericHead& a, const GenericHead& b) {
  EXPECT_TRUE(sameBytes(a.skin.vertices, b.skin.vertices));
  EXPECT_EQ(a.skin.indices, b.skin.indices);
  EXPECT_EQ(a.region, b.region);
  EXPECT_TRUE(sameBytes(a.leftEye.vertices, b.leftEye.vertices));
  EXPECT_EQ(a.leftEye.indices, b.leftEye.indices);
  EXPECT_TRUE(sameBytes(a.rightEye.vertices, b.rightEye.vertices));
  EXPECT_EQ(a.rightEye.indices, b.rightEye.indices);
  EXPECT_EQ(a.eyeTexture.width, b.eyeTexture.width);
  EXPECT_EQ(a.eyeTexture.height, b.eyeTexture.height);
  EXPECT_EQ(a.eyeTexture.pixels, b.eyeTexture.pixels);
  EXPECT_EQ(std::memcmp(a.fdp.data(), b.fdp.data(), sizeof a.fdp), 0);
  EXPECT_EQ(a.fdpVertex, b.fdpVertex);
  EXPECT_EQ(a.leftEyeCenter, b.leftEyeCenter);
  EXPECT_EQ(a.rightEyeCenter, b.rightEyeCenter);
}

struct CacheFolder {
  fs::path dir = fs::temp_directory_path() / ("facestyler_hcache_" + std::to_string(::getpid()));
  CacheFolder() {
    fs::remove_all(dir);
    ::setenv("FACESTYLER_CACHE_DIR", dir.c_str(), 1);
  }
  ~CacheFolder() {
    ::unsetenv("FACESTYLER_CACHE_DIR");
    fs::remove_all(dir);
  }
  std::vector<fs::path> files() const {
    std::vector<fs::path> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) out.push_back(e.path());
    return out;
  }
};

}  // namespace

TEST(HeadCache, RoundTripsEveryField) {
  const GenericHead& head = derived();
  ASSERT_GT(head.skin.vertices.size(), 1000u);
  ASSERT_FALSE(head.eyeTexture.empty());
  const std::vector<std::byte> bytes = serializeGenericHead(head, 42);
  expectSameHead(deserializeGenericHead(bytes, 42), head);
}

TEST(HeadCache, DamagedTruncatedOrForeignBytesAreRefused) {
  const std::vector<std::byte> bytes = serializeGenericHead(derived(), 42);
  std::string msg;
  EXPECT_EQ(errorKindOf([&] { deserializeGenericHead(bytes, 43); }, &msg), ErrorKind::InvalidInput);
  std::vector<std::byte> damaged = bytes;
  damaged[damaged.size() / 3] ^= std::byte{1};
  EXPECT_EQ(errorKindOf([&] { deserializeGenericHead(damaged, 42); }, &msg), ErrorKind::Format);
  EXPECT_NE(msg.find("checksum"), std::string::npos) << msg;
  const std::vector<std::byte> cut(bytes.begin(), bytes.begin() + std::ptrdiff_t(bytes.size() / 2));
  EXPECT_EQ(errorKindOf([&] { deserializeGenericHead(cut, 42); }), ErrorKind::Format);
  EXPECT_EQ(errorKindOf([&] { deserializeGenericHead(std::span(bytes).first(10), 42); }), ErrorKind::Format);
}

TEST(HeadCache, SecondLoadComesFromTheFileAndABadFileIsANote) {
  CacheFolder folder;
  ASSERT_FALSE(buildId().empty()) << "the build has no GNU build-id: nothing to key the cache on";
  std::vector<std::string> notes;
  const CacheNote note = [&](const std::string& n) { notes.push_back(n); };
  expectSameHead(loadMakeHumanHeadCached(kMakeHumanPath, note), derived());
  ASSERT_EQ(folder.files().size(), 1u) << "no cache file was written";
  const fs::path file = folder.files()[0];
  const auto written = fs::last_write_time(file);
  expectSameHead(loadMakeHumanHeadCached(kMakeHumanPath, note), derived());
  EXPECT_EQ(fs::last_write_time(file), written) << "a good cache was written again";
  EXPECT_TRUE(notes.empty()) << notes.front();

  // A damaged file: a note naming it, the head derived again, the file made good.
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(1000);
    f.put('\x7f');
  }
  expectSameHead(loadMakeHumanHeadCached(kMakeHumanPath, note), derived());
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find(file.string()), std::string::npos) << notes[0];
  EXPECT_NE(notes[0].find("checksum"), std::string::npos) << notes[0];
  notes.clear();
  expectSameHead(loadMakeHumanHeadCached(kMakeHumanPath, note), derived());
  EXPECT_TRUE(notes.empty()) << "the damaged file was not replaced";

  // A folder that cannot be made: a note, and the head all the same.
  ::setenv("FACESTYLER_CACHE_DIR", (file / "sub").c_str(), 1);
  expectSameHead(loadMakeHumanHeadCached(kMakeHumanPath, note), derived());
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("cannot keep a cache"), std::string::npos) << notes[0];
}

TEST(HeadCache, OldKeysArePrunedAndNoCacheMeansNone) {
  CacheFolder folder;
  fs::create_directories(folder.dir);
  for (int i = 0; i < 6; ++i) {
    std::ofstream(folder.dir / ("generic-head-old" + std::to_string(i) + ".bin")) << "stale";
    fs::last_write_time(folder.dir / ("generic-head-old" + std::to_string(i) + ".bin"),
                        fs::file_time_type::clock::now() - std::chrono::hours(10 - i));
  }
  std::ofstream(folder.dir / "unrelated.txt") << "kept";
  loadMakeHumanHeadCached(kMakeHumanPath, {});
  size_t heads = 0;
  for (const fs::path& p : folder.files()) heads += p.filename().string().rfind("generic-head-", 0) == 0;
  EXPECT_EQ(heads, 4u) << "the newest three old ones and the new one";
  EXPECT_TRUE(fs::exists(folder.dir / "generic-head-old5.bin"));
  EXPECT_FALSE(fs::exists(folder.dir / "generic-head-old0.bin"));
  EXPECT_TRUE(fs::exists(folder.dir / "unrelated.txt"));
  ::setenv("FACESTYLER_NO_CACHE", "1", 1);
  EXPECT_FALSE(cacheDirectory().has_value());
  ::unsetenv("FACESTYLER_NO_CACHE");
}
