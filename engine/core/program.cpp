#include "core/program.h"

#include "core/error.h"
#include "core/filesystem_error.h"

#include <cstdio>
#include <exception>
#include <filesystem>

namespace facestyler {

Program::Program(std::string name) : name_(std::move(name)), cacheNote_(cacheNotes_.collector()) {}

void Program::note(const std::string& text) const {
  std::fprintf(stderr, "%s: note: %s\n", name_.c_str(), text.c_str());
}

int Program::run(const std::function<int()>& body) {
  const auto fail = [&](const char* what) {
    std::fprintf(stderr, "%s: %s\n", name_.c_str(), what);
    return 1;
  };
  try {
    const int rc = body();
    if (rc == 0)
      if (const auto n = cacheNotes_.summary()) note(*n);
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
