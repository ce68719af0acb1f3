// The MakeHuman head, derived once per build and source file and then read
// back from the cache folder (core/cache_dir.h): deriving it (unzipping and
// parsing the Collada file, welding, the geometric rules) takes ~0.17 s of
// every start; reading it back ~0.01 s. The key is the source file's contents
// and this build's id, so a new build or another file derives it afresh.
#pragma once

#include "core/cache_dir.h"
#include "head/generic_head.h"

#include <cstddef>
#include <span>
#include <vector>

namespace facestyler {

// loadMakeHumanHead(path), through the cache. `note` hears about a cache that
// was ignored or could not be written (the head is right either way).
GenericHead loadMakeHumanHeadCached(const std::filesystem::path& path = kMakeHumanPath, const CacheNote& note = {});

// The cache file's form (exposed for tests): every field of the head, a
// header with the key, a checksum at the end.
std::vector<std::byte> serializeGenericHead(const GenericHead& head, std::uint64_t key);
// Throws Error(Format) saying what is wrong, Error(InvalidInput) on another key.
GenericHead deserializeGenericHead(std::span<const std::byte> bytes, std::uint64_t key);

}  // namespace facestyler
