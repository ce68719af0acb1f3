// 10,000 frames headless: resident memory stays within 5% of its level after warm-up.
#include "fap/fap_file.h"
#include "pipeline/headless_player.h"
#include "talking_head_fixture.h"

#include <fstream>
#include <unistd.h>

using namespace facestyler;

namespace {
size_t residentBytes() {
  std::ifstream statm("/proc/self/statm");
  size_t total = 0, resident = 0;
  statm >> total >> resident;
  return resident * size_t(::sysconf(_SC_PAGESIZE));
}
}  // namespace

class Soak : public test::TalkingHeadTest {};

TEST_F(Soak, TenThousandFramesKeepMemoryFlat) {
  const FapStream joy = readFap(std::filesystem::path(FACESTYLER_SHARED_DIR) / "data/fap/xface/joy.fap");
  PlayOptions options;
  options.width = 96;
  options.height = 96;
  options.frames = 1000;
  playHeadless(ctx(), *scene_, joy, options);  // warm-up
  const size_t warm = residentBytes();
  options.frames = 9000;
  const PlayStats stats = playHeadless(ctx(), *scene_, joy, options);
  const size_t after = residentBytes();
  std::printf("resident after warm-up %.1f MiB, after 10,000 frames %.1f MiB\n", double(warm) / 1048576.0,
              double(after) / 1048576.0);
  EXPECT_EQ(stats.frameMs.size(), 9000u);
  EXPECT_LE(double(after), double(warm) * 1.05);
}
