// Memory follows an input's meaning, not its bytes: 60 MB text inputs that no
// format allows (a FAP line of millions of numbers, a project or hair file of
// nothing but brackets, an FDP line of a million fields) are refused at the
// line that breaks the format, and the parse never grows the process by more
// than 5x the input + 300 MB (each parse runs in a forked child, which reports
// the growth of its peak resident size).
#include "core/error.h"
#include "fap/fap_file.h"
#include "hair/vrml.h"
#include "project/project.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <functional>
#include <string>

using namespace facestyler;

namespace {

constexpr size_t kInputBytes = 60u << 20;

struct ChildResult {
  long growthMiB = -1;
  std::string message;  // the Error's text ("" if none was thrown)
};

ChildResult parseInChild(const std::function<void()>& parse) {
  int fds[2];
  if (::pipe(fds) != 0) return {};
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    rusage before{}, after{};
    ::getrusage(RUSAGE_SELF, &before);
    std::string message;
    try {
      parse();
    } catch (const std::exception& e) {
      message = e.what();
    }
    ::getrusage(RUSAGE_SELF, &after);
    const long growth = (after.ru_maxrss - before.ru_maxrss) / 1024;  // ru_maxrss is in KiB
    message.resize(std::min<size_t>(message.size(), 400));
    const size_t n = message.size();
    (void)!::write(fds[1], &growth, sizeof growth);
    (void)!::write(fds[1], &n, sizeof n);
    (void)!::write(fds[1], message.data(), n);
    ::_exit(0);
  }
  ::close(fds[1]);
  ChildResult r;
  size_t n = 0;
  if (::read(fds[0], &r.growthMiB, sizeof r.growthMiB) == sizeof r.growthMiB && ::read(fds[0], &n, sizeof n) == sizeof n) {
    r.message.resize(n);
    size_t got = 0;
    while (got < n) {
      const ssize_t k = ::read(fds[0], r.message.data() + got, n - got);
      if (k <= 0) break;
      got += size_t(k);
    }
  }
  ::close(fds[0]);
  ::waitpid(pid, nullptr, 0);
  return r;
}

std::string repeated(const std::string& unit, size_t bytes) {
  std::string s;
  s.reserve(bytes + unit.size());
  while (s.size() < bytes) s += unit;
  return s;
}

void expectBounded(const ChildResult& r, const std::string& mustSay) {
  const long limit = long(5 * (kInputBytes >> 20) + 300);
  ASSERT_GE(r.growthMiB, 0) << "the child did not report";
  EXPECT_LE(r.growthMiB, limit) << "grew " << r.growthMiB << " MiB for a " << (kInputBytes >> 20) << " MB input";
  EXPECT_NE(r.message.find(mustSay), std::string::npos) << r.message;
  std::printf("%s -> +%ld MiB: %s\n", mustSay.c_str(), r.growthMiB, r.message.c_str());
}

}  // namespace

TEST(InputMemory, AFapLineOfMillionsOfNumbers) {
  std::string text = "2.1 big 25 1\n" + repeated("1 ", 136) + "\n";
  text += repeated("1 ", kInputBytes);
  expectBounded(parseInChild([&] { parseFap(text, "big.fap"); }), "big.fap:3: more than 80 fields on one line");
}

TEST(InputMemory, AProjectOfBraces) {
  const std::string text = "FaceStyler 1.0\nView \"front\" = " + repeated("{", kInputBytes);
  expectBounded(parseInChild([&] { parseFsp(text, "braces.fsp"); }), "braces.fsp:");
}

TEST(InputMemory, AHairFileOfBrackets) {
  const std::string text = "#VRML V2.0 utf8\n" + repeated("[", kInputBytes);
  expectBounded(parseInChild([&] { parseHairVrml(text, "brackets.wrl"); }), "brackets.wrl:");
}

TEST(InputMemory, AnFdpLineOfAMillionFields) {
  const std::string text = "FDP 1.0\n9.3 " + repeated("0.5 ", kInputBytes);
  expectBounded(parseInChild([&] { parseFdpFile(text, "wide.fdp"); }), "wide.fdp:2: more than 8 fields on one line");
}
