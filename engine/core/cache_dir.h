// Caches kept between runs (derived data that is costly to make and cheap to
// check): the folder, reading and writing its files, and the build's identity
// for keys that must change with the code. A cache is never needed: a missing,
// corrupt, foreign or unwritable one is a note (through `note`) and the work is
// done again.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace facestyler {

using CacheNote = std::function<void(const std::string&)>;

// What a program's caches had to say, said once after it succeeded: the first
// note and how many more (a cache is never needed; when the program fails,
// its error is what matters). Thread-safe: the head loads on its own thread.
class CacheNotes {
public:
  CacheNote collector();                 // keeps the first note, counts the rest
  std::optional<std::string> summary();  // that note (and "N more like it"), then forgotten
private:
  std::shared_ptr<struct CacheNotesState> state_ = makeState();
  static std::shared_ptr<struct CacheNotesState> makeState();
};

// $FACESTYLER_CACHE_DIR, else $XDG_CACHE_HOME/facestyler, else
// $HOME/.cache/facestyler; none with FACESTYLER_NO_CACHE=1 or no HOME.
std::optional<std::filesystem::path> cacheDirectory();

// The bytes of the cache file `name`, or nothing: absent (silently), or
// unreadable, not a regular file or over `maxBytes` (with a note).
std::optional<std::vector<std::byte>> readCacheFile(const std::string& name, std::uint64_t maxBytes,
                                                    const CacheNote& note);

// Writes the cache file atomically, creating the folder; a failure is a note.
// Files beside it whose names start with `prefix` beyond the `keep` newest
// (counting this one) are removed.
void writeCacheFile(const std::string& name, std::span<const std::byte> bytes, const CacheNote& note,
                    const std::string& prefix = {}, size_t keep = 4);

// The GNU build-id of the binary this code is linked into, as hex (empty if it
// has none): a key that changes whenever the code does.
const std::string& buildId();

// FNV-1a, 64-bit: a content key, not a defence against tampering (caches are
// checked structurally as they are read).
std::uint64_t fnv1a64(std::span<const std::byte> bytes, std::uint64_t seed = 14695981039346656037ull);

}  // namespace facestyler
