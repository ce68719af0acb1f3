#include "core/internal/fault_injection.h"

#include "core/error.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace facestyler {
namespace {

struct FaultPlan {
  enum class Mode { Off, Kill, Fail, Count } mode = Mode::Off;
  long at = 0;
};

FaultPlan readPlan() {
  FaultPlan plan;
  const char* env = std::getenv("FACESTYLER_TEST_FAULT");
  if (!env || !*env) return plan;
  const std::string s = env;
  if (s == "count") {
    plan.mode = FaultPlan::Mode::Count;
    return plan;
  }
  const auto at = s.find('@');
  if (at != std::string::npos) {
    const std::string mode = s.substr(0, at);
    plan.at = std::atol(s.c_str() + at + 1);
    if (mode == "kill") plan.mode = FaultPlan::Mode::Kill;
    if (mode == "fail") plan.mode = FaultPlan::Mode::Fail;
  }
  if (plan.mode == FaultPlan::Mode::Off || plan.at < 1) {
    std::fprintf(stderr, "FACESTYLER_TEST_FAULT=%s: expected kill@N, fail@N or count\n", env);
    std::exit(2);
  }
  return plan;
}

}  // namespace

void faultPoint(std::string_view what, std::string_view file, FaultMode mode) {
  const FaultPlan plan = readPlan();  // read each time: a test sets it for a forked child
  if (plan.mode == FaultPlan::Mode::Off) return;
  // Counted per process: a forked child starts from zero.
  static std::atomic<long> reached{0};
  static std::atomic<pid_t> counter{0};
  if (const pid_t self = ::getpid(); counter.exchange(self) != self) reached = 0;
  const long n = ++reached;
  if (plan.mode == FaultPlan::Mode::Count) {
    std::fprintf(stderr, "fault point %ld: %.*s %.*s\n", n, int(what.size()), what.data(), int(file.size()),
                 file.data());
    return;
  }
  if (n != plan.at) return;
  if (plan.mode == FaultPlan::Mode::Kill) std::raise(SIGKILL);
  if (mode == FaultMode::KillOnly) return;
  throwFileError(ErrorKind::Io, file, "injected failure at " + std::string(what) + " (FACESTYLER_TEST_FAULT)");
}

}  // namespace facestyler
