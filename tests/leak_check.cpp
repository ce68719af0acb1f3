// Under AddressSanitizer, the leak check runs when the last test has finished,
// not at process exit. At exit, the thread pools of the image and vision
// libraries (OpenImageIO, libheif, OpenCV) stop their threads from static
// destructors; a thread that exits while LeakSanitizer suspends and scans the
// others can crash its tracer ("Tracer caught signal 11"), failing a run that
// leaked nothing. After the last test those threads are idle, so the scan is
// stable, and it still sees every allocation the tests made and did not free
// (objects that live to exit are reachable from their globals). Once run, the
// end-of-process check is skipped.
#include <gtest/gtest.h>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>

namespace {

class LeakCheckAfterTheLastTest : public testing::Environment {
public:
  void TearDown() override { __lsan_do_leak_check(); }
};

[[maybe_unused]] testing::Environment* const kLeakCheck =
    testing::AddGlobalTestEnvironment(new LeakCheckAfterTheLastTest);

}  // namespace
#endif
