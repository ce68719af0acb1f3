// Collects what VK_LAYER_KHRONOS_validation reports through the debug-utils
// messenger. Tests fail on any entry; tools print entries to stderr.
#pragma once

#include <mutex>
#include <string>
#include <vector>

namespace facestyler::gpu {

class ValidationLog {
public:
  void add(std::string message);
  std::vector<std::string> messages() const;
  size_t count() const;
  void clear();
  // The programs' exit code for a run that was otherwise a success: 2 when the
  // layer reported anything (CI and the tests treat that as a failure), else 0.
  int exitCode() const { return count() ? 2 : 0; }
  // Also print each message to stderr as it arrives.
  void setEcho(bool echo) { echo_ = echo; }

private:
  mutable std::mutex mutex_;
  std::vector<std::string> messages_;
  bool echo_ = false;
};

}  // namespace facestyler::gpu
