// A folder of output files that changes in one atomic step (the bake's head).
//
//   OUT/current  -> bake-20261216-101502-4242-0    the set readers see
//   OUT/previous -> bake-20261216-095900-4100-0    kept for readers still on it
//   OUT/bake-.../                                  complete, fsynced sets
//   OUT/face.fdp -> current/face.fdp               one stable link per file
//   OUT/.lock                                      flock(2): one writer at a time
//
// A new set is written into OUT/<prefix>-<stamp>.incomplete, flushed, renamed
// to OUT/<prefix>-<stamp>, and becomes visible when the `current` link is
// replaced by rename(2): every path through OUT then switches at once. A kill
// at any instant leaves the whole old set or the whole new one. The next
// writer removes what a killed one left (incomplete folders, sets nothing
// points at), so at most two sets are kept. A reader that opens several
// files should resolve the folder once (resolveOutputSet) and read from there.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace facestyler {

struct OutputSetOptions {
  std::string prefix = "set";            // the versioned folders' names: "<prefix>-<stamp>"
  std::vector<std::string> knownNames;   // every file a set of this kind may hold
  std::function<void(const std::string&)> note;  // told when waiting for another writer
};

// Calls `stage(dir)` to write the new set's files into the empty folder `dir`
// and return their names (each one of knownNames), then publishes them in
// `outDir` (created if needed). Returns outDir/name for each file. On any
// error the previous set stays what readers see, and the error names the file.
std::vector<std::filesystem::path> publishOutputSet(
    const std::filesystem::path& outDir, const OutputSetOptions& options,
    const std::function<std::vector<std::string>(const std::filesystem::path& dir)>& stage);

// The folder holding the set a reader should read, fixed once: the target of
// dir/current, or `dir` itself for a plain folder of files.
std::filesystem::path resolveOutputSet(const std::filesystem::path& dir);

}  // namespace facestyler
