#include "batch/process.h"

#include "core/error.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

namespace facestyler::batch {

std::filesystem::path selfPath() {
  std::error_code ec;
  std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error(ErrorKind::Io, "cannot find this program (/proc/self/exe): " + ec.message());
  return self;
}

pid_t startChild(const std::vector<std::string>& args, const std::filesystem::path& log) {
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int logFd = -1;
  if (!log.empty()) {
    logFd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (logFd < 0)
      throwFileError(ErrorKind::Io, log.string(), std::string("cannot be opened: ") + std::strerror(errno));
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    if (logFd >= 0) ::close(logFd);
    throw Error(ErrorKind::Io, "cannot start " + args[0] + ": " + std::strerror(errno));
  }
  if (pid == 0) {  // the child: only async-signal-safe calls until exec
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the parent died before the line above
    if (logFd >= 0) {
      ::dup2(logFd, STDOUT_FILENO);
      ::dup2(logFd, STDERR_FILENO);
      const int null = ::open("/dev/null", O_RDONLY);
      if (null >= 0) ::dup2(null, STDIN_FILENO);
    }
    ::execv(argv[0], argv.data());
    const char msg[] = "facestyler: batch: cannot run the job's program\n";
    (void)!::write(STDERR_FILENO, msg, sizeof msg - 1);
    ::_exit(127);
  }
  if (logFd >= 0) ::close(logFd);
  return pid;
}

std::optional<Exit> waitChild(pid_t pid) {
  int status = 0;
  rusage usage{};
  pid_t got = 0;
  while ((got = ::wait4(pid, &status, 0, &usage)) < 0) {
    if (errno == ECHILD) return std::nullopt;
    if (errno != EINTR) throw Error(ErrorKind::Io, std::string("waiting for a job: ") + std::strerror(errno));
  }
  Exit e;
  e.pid = got;
  e.maxRssKb = usage.ru_maxrss;
  if (WIFSIGNALED(status)) {
    e.signal = WTERMSIG(status);
    e.code = 128 + e.signal;
  } else {
    e.code = WEXITSTATUS(status);
  }
  return e;
}

std::string Exit::describe() const {
  if (signal) return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  return "exit " + std::to_string(code);
}

}  // namespace facestyler::batch
