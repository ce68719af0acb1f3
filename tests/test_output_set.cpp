// The output set (core/output_set): a folder whose files change in one step.
// Writers run in forked children so a test can kill one (SIGKILL, at every
// fault point), starve it of disk (RLIMIT_FSIZE) or run two at once; the
// parent only reads bytes and checks that what a reader sees is always the
// whole old set or the whole new one.
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/output_set.h"
#include "image/image_io.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace facestyler;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kKnown = {"a.txt", "b.txt", "map.png", "map.ppm", "only_old.txt", "only_new.txt", "big.bin"};

// One set's contents: its files and the seed their bytes come from.
struct SetSpec {
  int seed;
  std::vector<std::string> names;
  size_t bigBytes = 0;  // a "big.bin" of this size, when > 0
};

Image8 pattern(int seed) {
  Image8 img(48, 40);
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = std::uint8_t((i * 7 + size_t(seed) * 31) & 0xff);
  return img;
}

std::vector<std::string> stageSet(const fs::path& dir, const SetSpec& spec) {
  std::vector<std::string> names;
  for (const std::string& n : spec.names) {
    if (n.ends_with(".png") || n.ends_with(".ppm"))
      saveImage(dir / n, pattern(spec.seed));
    else
      writeFileAtomically(dir / n, n + " of set " + std::to_string(spec.seed) + "\n");
    names.push_back(n);
  }
  if (spec.bigBytes) {
    writeFileAtomically(dir / "big.bin", std::string(spec.bigBytes, char('a' + spec.seed % 26)));
    names.push_back("big.bin");
  }
  return names;
}

OutputSetOptions options(std::function<void(const std::string&)> note = {}) {
  OutputSetOptions o;
  o.prefix = "bake";
  o.knownNames = kKnown;
  o.note = std::move(note);
  return o;
}

// Runs `body` in a forked child; returns its wait status.
int inChild(const std::function<int()>& body) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    int rc = 1;
    try {
      rc = body();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "child: %s\n", e.what());
      rc = 1;
    }
    std::fflush(nullptr);
    ::_exit(rc);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

int publishInChild(const fs::path& out, const SetSpec& spec, const char* fault = nullptr) {
  return inChild([&] {
    if (fault) ::setenv("FACESTYLER_TEST_FAULT", fault, 1);
    publishOutputSet(out, options(), [&](const fs::path& dir) { return stageSet(dir, spec); });
    return 0;
  });
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// What a reader sees through the stable names: name -> bytes, for those that open.
using Snapshot = std::map<std::string, std::string>;
Snapshot seen(const fs::path& dir) {
  Snapshot s;
  std::error_code ec;
  for (const std::string& n : kKnown)
    if (fs::is_regular_file(dir / n, ec)) s[n] = readAll(dir / n);
  return s;
}

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

class OutputSet : public ::testing::Test {
protected:
  void SetUp() override {
    root = fs::temp_directory_path() / ("facestyler_output_set_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root);
    fs::create_directories(root);
  }
  void TearDown() override { fs::remove_all(root); }
  fs::path root;
  const SetSpec oldSet{1, {"a.txt", "b.txt", "map.png", "map.ppm", "only_old.txt"}};
  const SetSpec newSet{2, {"a.txt", "b.txt", "map.png", "map.ppm", "only_new.txt"}};
};

}  // namespace

TEST_F(OutputSet, PublishesReplacesAndKeepsTwoSets) {
  const fs::path out = root / "out";
  ASSERT_EQ(publishInChild(out, oldSet), 0);
  const Snapshot a = seen(out);
  EXPECT_EQ(a.size(), 5u);
  EXPECT_EQ(a.at("a.txt"), "a.txt of set 1\n");
  ASSERT_EQ(publishInChild(out, newSet), 0);
  const Snapshot b = seen(out);
  EXPECT_EQ(b.size(), 5u);
  EXPECT_EQ(b.at("a.txt"), "a.txt of set 2\n");
  EXPECT_FALSE(b.contains("only_old.txt")) << "a name the new set lacks still reads";
  EXPECT_FALSE(fs::exists(fs::symlink_status(out / "only_old.txt"))) << "its link was not removed";
  EXPECT_NE(a.at("map.png"), b.at("map.png"));
  // The reader's fixed view is the same set; the previous one is kept for readers on it.
  EXPECT_EQ(seen(resolveOutputSet(out)), b);
  EXPECT_EQ(seen(out / "previous"), a);
  // Many more bakes: never more than two sets on disk.
  for (int i = 3; i < 7; ++i) ASSERT_EQ(publishInChild(out, {i, {"a.txt", "map.ppm"}}), 0);
  size_t sets = 0;
  for (const std::string& n : listing(out)) sets += n.starts_with("bake-");
  EXPECT_EQ(sets, 2u);
  EXPECT_EQ(readAll(out / "a.txt"), "a.txt of set 6\n");
}

TEST_F(OutputSet, AKillAtAnyPointLeavesTheWholeOldOrTheWholeNewSet) {
  const fs::path base = root / "base";
  ASSERT_EQ(publishInChild(base, oldSet), 0);
  ASSERT_EQ(publishInChild(root / "reference", newSet), 0);
  const Snapshot oldSeen = seen(base), newSeen = seen(root / "reference");
  int killed = 0, sawOld = 0, sawNew = 0;
  for (int at = 1; at < 400; ++at) {
    const fs::path out = root / ("kill" + std::to_string(at));
    fs::copy(base, out, fs::copy_options::recursive | fs::copy_options::copy_symlinks);
    const std::string fault = "kill@" + std::to_string(at);
    const int status = publishInChild(out, newSet, fault.c_str());
    const Snapshot now = seen(out);
    ASSERT_TRUE(now == oldSeen || now == newSeen) << "a mixed set after " << fault;
    EXPECT_EQ(seen(resolveOutputSet(out)), now) << "the resolved folder differs from the names, after " << fault;
    if (WIFEXITED(status)) {
      ASSERT_EQ(WEXITSTATUS(status), 0);
      EXPECT_EQ(now, newSeen);
      break;
    }
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << fault;
    ++killed;
    (now == oldSeen ? sawOld : sawNew)++;
    // The next writer cleans up what the killed one left, and publishes.
    ASSERT_EQ(publishInChild(out, {3, {"a.txt"}}), 0);
    for (const std::string& n : listing(out)) {
      EXPECT_EQ(n.find(".incomplete"), std::string::npos) << n << " left after " << fault;
      EXPECT_EQ(n.find(".link-"), std::string::npos) << n << " left after " << fault;
      EXPECT_EQ(n.find(".tmp-"), std::string::npos) << n << " left after " << fault;
    }
    size_t sets = 0;
    for (const std::string& n : listing(out)) sets += n.starts_with("bake-");
    EXPECT_LE(sets, 2u) << "after " << fault;
    fs::remove_all(out);
  }
  // The points cover the staging writes (half-written files, fsyncs, renames) and the switch.
  EXPECT_GE(killed, 20);
  EXPECT_GT(sawOld, 0);
  EXPECT_GT(sawNew, 0);
}

TEST_F(OutputSet, AFailureAtAnyPointLeavesTheOldSetAndNothingElse) {
  const fs::path out = root / "out";
  ASSERT_EQ(publishInChild(out, oldSet), 0);
  const Snapshot before = seen(out);
  const std::set<std::string> names = listing(out);
  int failures = 0;
  for (int at = 1; at < 400; ++at) {
    const std::string fault = "fail@" + std::to_string(at);
    const int status = publishInChild(out, newSet, fault.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << fault;
    if (WEXITSTATUS(status) == 0) break;
    ++failures;
    // Failures after the switch are not failures of the set: the points before it.
    ASSERT_EQ(seen(out), before) << "the old set changed after " << fault;
    ASSERT_EQ(listing(out), names) << "a failed write left something behind, " << fault;
  }
  EXPECT_GE(failures, 20);
}

TEST_F(OutputSet, AFullDiskIsAnErrorNamingTheFileAndKeepsTheOldSet) {
  const fs::path out = root / "out";
  ASSERT_EQ(publishInChild(out, oldSet), 0);
  const Snapshot before = seen(out);
  const fs::path log = root / "child.err";
  SetSpec big = newSet;
  big.bigBytes = 200000;
  const int status = inChild([&] {
    // The kernel refuses writes past 64 KiB (EFBIG), as a full disk or a quota does (ENOSPC, EDQUOT).
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{65536, 65536};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      publishOutputSet(out, options(), [&](const fs::path& dir) { return stageSet(dir, big); });
    } catch (const Error& e) {
      std::ofstream(log) << e.what();
      return 1;
    }
    return 0;
  });
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string message = readAll(log);
  EXPECT_EQ(message, (out / "big.bin").string() + ": cannot write: File too large");
  EXPECT_EQ(seen(out), before);
  for (const std::string& n : listing(out)) EXPECT_EQ(n.find(".incomplete"), std::string::npos) << n;
}

TEST_F(OutputSet, ConcurrentWritersSerializeAndNeverMix) {
  const fs::path out = root / "out";
  ASSERT_EQ(publishInChild(out, oldSet), 0);
  const fs::path waited = root / "waited";
  auto slowWriter = [&](SetSpec spec) {
    return [&, spec] {
      publishOutputSet(out, options([&](const std::string& note) { std::ofstream(waited) << note; }),
                       [&](const fs::path& dir) {
                         auto names = stageSet(dir, spec);
                         std::this_thread::sleep_for(std::chrono::milliseconds(300));  // overlap the other writer
                         return names;
                       });
      return 0;
    };
  };
  std::fflush(nullptr);
  std::vector<pid_t> children;
  for (int seed : {5, 6}) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      int rc = 1;
      try {
        rc = slowWriter({seed, {"a.txt", "b.txt", "map.png", "map.ppm"}})();
      } catch (const std::exception& e) {
        std::fprintf(stderr, "child: %s\n", e.what());
      }
      ::_exit(rc);
    }
    children.push_back(pid);
  }
  // A reader polls all the while: never a mix.
  std::set<std::string> versionsSeen;
  bool running = true;
  while (running) {
    // A reader of several files resolves the folder once (a set it resolved may
    // be gone two bakes later: then files are missing, never mixed).
    const Snapshot s = seen(resolveOutputSet(out));
    std::set<char> seeds;
    for (const auto& [name, bytes] : s)
      if (name.ends_with(".txt") && bytes.size() >= 2) seeds.insert(bytes[bytes.size() - 2]);
    if (!seeds.empty()) {
      ASSERT_EQ(seeds.size(), 1u) << "a reader saw text files from two sets";
      versionsSeen.insert(std::string(1, *seeds.begin()));
    }
    running = false;
    for (pid_t p : children) running |= ::waitpid(p, nullptr, WNOHANG) == 0;
  }
  for (pid_t p : children) {
    int status = 0;
    ::waitpid(p, &status, 0);
  }
  const Snapshot final = seen(out);
  ASSERT_EQ(final.size(), 4u);
  const std::string a = final.at("a.txt"), b = final.at("b.txt");
  EXPECT_EQ(a[a.size() - 2], b[b.size() - 2]) << "the final set is mixed";
  EXPECT_TRUE(fs::exists(waited)) << "the second writer did not wait for the first";
  EXPECT_NE(readAll(waited).find("waiting for another writer"), std::string::npos);
}

TEST_F(OutputSet, ANameTakenByAFolderIsNamedWithTheRealCause) {
  const fs::path out = root / "out";
  ASSERT_EQ(publishInChild(out, oldSet), 0);
  const Snapshot before = seen(out);
  fs::create_directories(out / "only_new.txt" / "inside");
  try {
    publishOutputSet(out, options(), [&](const fs::path& dir) { return stageSet(dir, newSet); });
    FAIL() << "a folder in the way was replaced";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("only_new.txt: cannot link into place: Is a directory"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(seen(out), before);
  EXPECT_TRUE(fs::is_directory(out / "only_new.txt" / "inside"));
}

TEST_F(OutputSet, AdoptsAFolderOfPlainFilesFromAnOlderVersion) {
  const fs::path out = root / "out";
  fs::create_directories(out / ".staging-12345");  // what older versions left when killed
  writeFileAtomically(out / ".staging-12345" / "face.png", "partial");
  writeFileAtomically(out / "a.txt", "plain a\n");
  writeFileAtomically(out / "only_old.txt", "plain old\n");
  writeFileAtomically(out / "notes.txt", "the user's own file\n");
  // Killed part way through adopting: still the plain files' contents.
  for (int at = 1; at < 40; ++at) {
    const fs::path o = root / ("adopt" + std::to_string(at));
    fs::copy(out, o, fs::copy_options::recursive);
    const std::string fault = "kill@" + std::to_string(at);
    const int status = publishInChild(o, newSet, fault.c_str());
    const Snapshot now = seen(o);
    if (WIFEXITED(status)) break;
    const bool old = now.size() == 2 && now.at("a.txt") == "plain a\n" && now.at("only_old.txt") == "plain old\n";
    const bool fresh = now.size() == 5 && now.at("a.txt") == "a.txt of set 2\n";
    EXPECT_TRUE(old || fresh) << "a mixed set after " << fault;
  }
  ASSERT_EQ(publishInChild(out, newSet), 0);
  EXPECT_EQ(readAll(out / "a.txt"), "a.txt of set 2\n");
  EXPECT_FALSE(fs::exists(out / "only_old.txt"));
  EXPECT_EQ(readAll(out / "previous" / "only_old.txt"), "plain old\n");
  EXPECT_EQ(readAll(out / "notes.txt"), "the user's own file\n") << "a file that is not the set's was touched";
  EXPECT_FALSE(fs::exists(out / ".staging-12345"));
}
