// Child processes of a batch: each job runs in its own process (one GPU
// context each), so a crash stays inside one job. A child dies with its
// parent (PR_SET_PDEATHSIG): killing the batch leaves nothing running.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace facestyler::batch {

// This program, for running itself as a child.
std::filesystem::path selfPath();

// Starts args (args[0] a path) with stdout and stderr appended to `log` (or
// inherited, if empty). Throws Error(Io) if it cannot start.
pid_t startChild(const std::vector<std::string>& args, const std::filesystem::path& log);

struct Exit {
  pid_t pid = 0;
  int code = 0;                  // exit status, or 128 + the signal that ended it
  int signal = 0;                // the signal, if one ended it
  long maxRssKb = 0;             // the child's peak resident memory
  std::string describe() const;  // "exit 1", "killed by signal 9 (Killed)"
};

// Waits for `pid`, or for any child when pid is -1; nullopt when no child is left.
std::optional<Exit> waitChild(pid_t pid);

}  // namespace facestyler::batch
