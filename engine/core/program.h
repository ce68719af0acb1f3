// A program's voice and the guard round its main, shared by the command line,
// the viewer and the editor: notes as "NAME: note: ..." on stderr, the cache's
// notes said once after a run that succeeded (core/cache_dir.h), and every
// error that reaches the top as one line "NAME: message" with exit code 1 —
// a facestyler::Error as it is, a filesystem error classified and naming its
// path (core/filesystem_error.h), anything else as "unexpected error".
#pragma once

#include "core/cache_dir.h"

#include <functional>
#include <string>

namespace facestyler {

class Program {
public:
  explicit Program(std::string name);

  const std::string& name() const { return name_; }
  void note(const std::string& text) const;
  // Collects a cache's note for the summary said after success.
  const CacheNote& cacheNote() const { return cacheNote_; }

  // Runs `body`, returning its exit code; an exception becomes one line on
  // stderr and 1. When the body returns 0 the cache's notes are said.
  int run(const std::function<int()>& body);

private:
  std::string name_;
  CacheNotes cacheNotes_;
  CacheNote cacheNote_;
};

}  // namespace facestyler
