#include "bench/spawn.h"

#include "core/error.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

extern char** environ;

namespace facestyler::bench {

std::filesystem::path viewerPath(const std::string& who) {
  if (const char* v = std::getenv("FACESTYLER_VIEWER"); v && *v) return v;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  for (const auto& candidate :
       {self.parent_path() / "facestyler-viewer", self.parent_path().parent_path() / "viewer" / "facestyler-viewer"})
    if (!ec && std::filesystem::exists(candidate)) return candidate;
  throw Error(ErrorKind::Io, who + ": no facestyler-viewer beside " + self.string() +
                                 " (build it, or name it with FACESTYLER_VIEWER)");
}

int runProgram(const std::vector<std::string>& args, const std::string& who) {
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0)
    throw Error(ErrorKind::Io, who + ": cannot start " + args[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw Error(ErrorKind::Io, who + ": lost " + args[0] + ": " + std::strerror(errno));
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace facestyler::bench
