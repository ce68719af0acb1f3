#include "core/cache_dir.h"

#include "core/atomic_file.h"
#include "core/error.h"

#include <elf.h>
#include <link.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>

namespace facestyler {
namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

struct BuildIdSearch {
  std::uintptr_t address = 0;
  std::string hex;
};

int findBuildId(dl_phdr_info* info, size_t, void* data) {
  auto* search = static_cast<BuildIdSearch*>(data);
  bool mine = false;
  for (int i = 0; i < info->dlpi_phnum && !mine; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    const std::uintptr_t start = info->dlpi_addr + ph.p_vaddr;
    mine = ph.p_type == PT_LOAD && search->address >= start && search->address < start + ph.p_memsz;
  }
  if (!mine) return 0;
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    if (ph.p_type != PT_NOTE) continue;
    // The loader gives segment addresses as integers. NOLINTNEXTLINE(performance-no-int-to-ptr)
    const auto* p = reinterpret_cast<const unsigned char*>(info->dlpi_addr + ph.p_vaddr);
    const unsigned char* end = p + ph.p_memsz;
    while (p + sizeof(ElfW(Nhdr)) <= end) {
      ElfW(Nhdr) n;
      std::memcpy(&n, p, sizeof n);
      const unsigned char* name = p + sizeof n;
      const unsigned char* desc = name + ((n.n_namesz + 3) & ~3u);
      if (desc + n.n_descsz > end) break;
      if (n.n_type == NT_GNU_BUILD_ID && n.n_namesz == 4 && std::memcmp(name, "GNU", 4) == 0) {
        static const char* digits = "0123456789abcdef";
        for (unsigned k = 0; k < n.n_descsz; ++k) {
          search->hex += digits[desc[k] >> 4];
          search->hex += digits[desc[k] & 15];
        }
        return 1;
      }
      p = desc + ((n.n_descsz + 3) & ~3u);
    }
  }
  return 1;  // our object, without a build-id
}

}  // namespace

struct CacheNotesState {
  std::mutex mutex;
  std::optional<std::string> first;
  size_t count = 0;
};

std::shared_ptr<CacheNotesState> CacheNotes::makeState() { return std::make_shared<CacheNotesState>(); }

CacheNote CacheNotes::collector() {
  return [state = state_](const std::string& note) {
    std::lock_guard lock(state->mutex);
    if (!state->first) state->first = note;
    ++state->count;
  };
}

std::optional<std::string> CacheNotes::summary() {
  std::lock_guard lock(state_->mutex);
  std::optional<std::string> out = state_->first;
  if (out && state_->count > 1) *out += " (and " + std::to_string(state_->count - 1) + " more like it)";
  state_->first.reset();
  state_->count = 0;
  return out;
}

std::optional<std::filesystem::path> cacheDirectory() {
  if (env("FACESTYLER_NO_CACHE") == "1") return std::nullopt;
  if (const std::string dir = env("FACESTYLER_CACHE_DIR"); !dir.empty()) return std::filesystem::path(dir);
  if (const std::string xdg = env("XDG_CACHE_HOME"); !xdg.empty() && xdg.front() == '/')
    return std::filesystem::path(xdg) / "facestyler";
  if (const std::string home = env("HOME"); !home.empty()) return std::filesystem::path(home) / ".cache" / "facestyler";
  return std::nullopt;
}

std::optional<std::vector<std::byte>> readCacheFile(const std::string& name, std::uint64_t maxBytes,
                                                    const CacheNote& note) {
  const auto dir = cacheDirectory();
  if (!dir) return std::nullopt;
  const std::filesystem::path path = *dir / name;
  std::error_code ec;
  const auto status = std::filesystem::symlink_status(path, ec);
  if (ec || !std::filesystem::exists(status)) return std::nullopt;
  auto say = [&](const std::string& why) {
    if (note) note("ignoring the cache file " + path.string() + ": " + why);
    return std::nullopt;
  };
  if (!std::filesystem::is_regular_file(status)) return say("not a regular file");
  const std::uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) return say(ec.message());
  if (size > maxBytes) return say("larger than " + std::to_string(maxBytes) + " bytes");
  std::vector<std::byte> bytes(size);
  std::ifstream in(path, std::ios::binary);
  if (!in || !in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size)) ||
      in.gcount() != std::streamsize(size))
    return say("cannot read it");
  return bytes;
}

void writeCacheFile(const std::string& name, std::span<const std::byte> bytes, const CacheNote& note,
                    const std::string& prefix, size_t keep) {
  const auto dir = cacheDirectory();
  if (!dir) return;
  try {
    std::filesystem::create_directories(*dir);
    writeBytesAtomically(*dir / name, bytes);
  } catch (const std::exception& e) {
    if (note) note(std::string("cannot keep a cache: ") + e.what());
    return;
  }
  if (prefix.empty()) return;
  std::vector<std::pair<std::filesystem::file_time_type, std::filesystem::path>> others;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(*dir, ec)) {
    const std::string file = entry.path().filename().string();
    if (file.rfind(prefix, 0) == 0 && file != name && entry.is_regular_file(ec))
      others.emplace_back(entry.last_write_time(ec), entry.path());
  }
  std::sort(others.begin(), others.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (size_t i = keep > 0 ? keep - 1 : 0; i < others.size(); ++i) std::filesystem::remove(others[i].second, ec);
}

const std::string& buildId() {
  static const std::string id = [] {
    BuildIdSearch search;
    search.address = reinterpret_cast<std::uintptr_t>(&findBuildId);
    dl_iterate_phdr(findBuildId, &search);
    return search.hex;
  }();
  return id;
}

std::uint64_t fnv1a64(std::span<const std::byte> bytes, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (const std::byte b : bytes) {
    h ^= std::uint64_t(b);
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace facestyler
