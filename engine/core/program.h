// A program's voice and the guard round its main, shared by the command line,
// the viewer and the editor: notes as "NAME: note: ..." on stderr (a command
// line's said after the run succeeds, so a run that fails says its error
// alone), the cache's notes said once after a run that succeeded
// (core/cache_dir.h), and every
// error that reaches the top as one line "NAME: message" with exit code 1 —
// a facestyler::Error as it is, a filesystem error classified and naming its
// path (core/filesystem_error.h), anything else as "unexpected error".
#pragma once

#include "core/cache_dir.h"

#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace facestyler {

class Program {
public:
  explicit Program(std::string name);

  const std::string& name() const { return name_; }
  // Said now, or with deferNotes after the run succeeds (any thread).
  void note(const std::string& text) const;
  // Said now, even with deferNotes: what the user waits on, or an event of a live session.
  void noteNow(const std::string& text) const;
  // A command line's notes wait for the run's outcome: said after it succeeds,
  // dropped when it fails (the error is what matters then).
  void deferNotes(bool defer) { defer_ = defer; }
  // Collects a cache's note for the summary said after success.
  const CacheNote& cacheNote() const { return cacheNote_; }

  // Runs `body`, returning its exit code; an exception becomes one line on
  // stderr and 1. When the body returns 0 the cache's notes are said.
  int run(const std::function<int()>& body);

private:
  std::string name_;
  bool defer_ = false;
  mutable std::mutex mutex_;
  mutable std::vector<std::string> pending_;
  CacheNotes cacheNotes_;
  CacheNote cacheNote_;
};

}  // namespace facestyler
