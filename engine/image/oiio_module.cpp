#include "image/internal/oiio_module.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string_view>

namespace facestyler::oiio {
namespace {

// Where the module is looked for: beside this code first (the program's
// ../lib/facestyler/ once installed, ../lib/ in the build tree; the folder of
// libfacestyler.so when a host loaded the C API), the build tree's path last (for
// programs in the build tree).
std::vector<std::string> candidates() {
  std::vector<std::string> paths;
  if (const char* env = std::getenv("FACESTYLER_IMAGE_MODULE"); env && *env) return {env};  // only there
  const auto besides = [&](const std::filesystem::path& dir) {
    paths.push_back((dir / "facestyler" / "libfacestyler_oiio.so").string());
    paths.push_back((dir / "libfacestyler_oiio.so").string());
  };
  Dl_info self{};
  if (::dladdr(reinterpret_cast<void*>(&candidates), &self) != 0 && self.dli_fname &&
      std::string_view(self.dli_fname).find(".so") != std::string_view::npos)
    besides(std::filesystem::path(self.dli_fname).parent_path());
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    besides(exe.parent_path().parent_path() / "lib");
    paths.push_back((exe.parent_path() / "libfacestyler_oiio.so").string());
  }
#if defined(FACESTYLER_IMAGE_MODULE_PATH) && defined(FACESTYLER_BUILD_TREE)
  // The build tree's module, only for a program run from that tree: an installed
  // program never reaches back to where it was built.
  if (!ec && exe.string().starts_with(std::string(FACESTYLER_BUILD_TREE) + "/"))
    paths.emplace_back(FACESTYLER_IMAGE_MODULE_PATH);
#endif
  return paths;
}

struct Loaded {
  const Api* api = nullptr;
  std::string why;  // when api is null
};

Loaded load() {
  Loaded l;
  for (const std::string& path : candidates()) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      l.why += (l.why.empty() ? "" : "; ") + path + ": no such file";
      continue;
    }
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);  // kept open for the process's life
    if (!handle) {
      const char* e = ::dlerror();
      l.why += (l.why.empty() ? "" : "; ") + std::string(e ? e : path + ": cannot load");
      continue;
    }
    auto entry = reinterpret_cast<const Api* (*)()>(::dlsym(handle, "facestyler_oiio_api"));
    const Api* api = entry ? entry() : nullptr;
    if (!api || api->version != kApiVersion) {
      l.why += (l.why.empty() ? "" : "; ") + path + ": not this build's image module";
      ::dlclose(handle);
      continue;
    }
    l.api = api;
    return l;
  }
  return l;
}

}  // namespace

const Api& api(const std::string& forFile) {
  static std::once_flag once;
  static Loaded loaded;
  std::call_once(once, [] { loaded = load(); });
  if (!loaded.api)
    throwFileError(ErrorKind::Io, forFile,
                   "this image format needs OpenImageIO, whose module (libfacestyler_oiio.so) could not be loaded: " +
                       loaded.why + " (set FACESTYLER_IMAGE_MODULE to its path)");
  return *loaded.api;
}

void raise(const Failure& f) { throw Error(f.kind, f.message); }

}  // namespace facestyler::oiio
