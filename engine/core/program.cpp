#include "core/program.h"

#include "core/error.h"
#include "core/internal/filesystem_error.h"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <utility>

namespace facestyler {

Program::Program(std::string name) : name_(std::move(name)), cacheNote_(cacheNotes_.collector()) {}

void Program::note(const std::string& text) const {
  if (defer_) {
    const std::lock_guard lock(mutex_);
    pending_.push_back(text);
    return;
  }
  noteNow(text);
}

void Program::noteNow(const std::string& text) const {
  std::fprintf(stderr, "%s: note: %s\n", name_.c_str(), text.c_str());
}

int Program::run(const std::function<int()>& body) {
  const auto fail = [&](const char* what) {
    std::fprintf(stderr, "%s: %s\n", name_.c_str(), what);
    return 1;
  };
  const auto said = [&] {
    const std::lock_guard lock(mutex_);
    return std::exchange(pending_, {});
  };
  try {
    const int rc = body();
    for (const std::string& n : said()) noteNow(n);  // a run that returned: its notes, whatever its code
    if (rc == 0)
      if (const auto n = cacheNotes_.summary()) noteNow(*n);
    return rc;
  } catch (const Error& e) {
    return fail(e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    return fail(fileSystemError(e).what());
  } catch (const std::exception& e) {
    return fail(("unexpected error: " + std::string(e.what())).c_str());
  } catch (...) {
    return fail("unexpected error");
  }
}

}  // namespace facestyler
