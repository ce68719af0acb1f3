#include "core/output_set.h"

#include "core/internal/durable_file.h"
#include "core/error.h"
#include "core/internal/fault_injection.h"
#include "core/file_lock.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <optional>
#include <regex>
#include <system_error>
#include <unistd.h>

namespace facestyler {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCurrent = "current";
constexpr const char* kPrevious = "previous";

std::string uniqueSuffix() {
  static std::atomic<unsigned> counter{0};
  return std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

std::string newStamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  ::localtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", &tm);
  static std::atomic<unsigned> sets{0};
  return std::string(buf) + "-" + std::to_string(::getpid()) + "-" + std::to_string(sets++);
}

bool isSymlink(const fs::path& p) {
  std::error_code ec;
  return fs::is_symlink(fs::symlink_status(p, ec));
}

std::optional<std::string> linkTarget(const fs::path& p) {
  if (!isSymlink(p)) return std::nullopt;
  std::error_code ec;
  fs::path t = fs::read_symlink(p, ec);
  if (ec) return std::nullopt;
  return t.string();
}

// Points `link` at `target` in one rename(2); a name taken by a folder or
// anything else that cannot be replaced is an error naming it.
void replaceSymlink(const fs::path& link, const std::string& target) {
  const fs::path tmp = link.parent_path() / ("." + link.filename().string() + ".link-" + uniqueSuffix());
  std::error_code ec;
  fs::create_symlink(target, tmp, ec);
  if (ec) throwFileError(ErrorKind::Io, link.string(), "cannot create a link: " + ec.message());
  try {
    faultPoint("link", link.string());
    fs::rename(tmp, link, ec);
    if (ec) throwFileError(ErrorKind::Io, link.string(), "cannot link into place: " + ec.message());
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
}

bool isSetName(const std::string& name, const std::string& prefix) {
  static const std::regex stamp(R"(-[0-9]{8}-[0-9]{6}-[0-9]+-[0-9]+(\.incomplete)?)");
  return name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0 &&
         std::regex_match(name.substr(prefix.size()), stamp);
}

// What killed writers leave: incomplete folders, sets no link points at,
// temporary links and files; and the older staging folders ".staging-<pid>".
void removeLeftovers(const fs::path& outDir, const std::string& prefix) {
  static const std::regex temporary(R"(\..+\.(link|tmp)-[0-9]+-[0-9]+.*|\.staging-[0-9]+)");
  const std::optional<std::string> keep[] = {linkTarget(outDir / kCurrent), linkTarget(outDir / kPrevious)};
  std::error_code ec;
  std::vector<fs::path> doomed;
  for (const fs::directory_entry& e : fs::directory_iterator(outDir, ec)) {
    const std::string name = e.path().filename().string();
    const bool kept = std::any_of(std::begin(keep), std::end(keep), [&](const auto& k) { return k && *k == name; });
    if (kept || e.is_symlink(ec)) {
      if (!kept && std::regex_match(name, temporary)) doomed.push_back(e.path());
      continue;
    }
    if (isSetName(name, prefix) || std::regex_match(name, temporary)) doomed.push_back(e.path());
  }
  for (const fs::path& p : doomed) fs::remove_all(p, ec);
}

// A folder of plain files from an older version: its files are hard-linked
// into a set and each name becomes a link to the same contents, so readers
// keep seeing the old files throughout.
void adoptPlainFiles(const fs::path& outDir, const OutputSetOptions& options) {
  if (isSymlink(outDir / kCurrent)) return;
  std::vector<std::string> plain;
  std::error_code ec;
  for (const std::string& n : options.knownNames)
    if (fs::is_regular_file(fs::symlink_status(outDir / n, ec))) plain.push_back(n);
  if (plain.empty()) return;
  const std::string setName = options.prefix + "-" + newStamp();
  const fs::path staging = outDir / (setName + ".incomplete");
  fs::create_directory(staging, ec);
  if (ec) throwFileError(ErrorKind::Io, staging.string(), "cannot create: " + ec.message());
  for (const std::string& n : plain) {
    fs::create_hard_link(outDir / n, staging / n, ec);
    if (ec) fs::copy_file(outDir / n, staging / n, ec);
    if (ec) throwFileError(ErrorKind::Io, (outDir / n).string(), "cannot keep the previous file: " + ec.message());
  }
  syncDirectory(staging);
  fs::rename(staging, outDir / setName, ec);
  if (ec) throwFileError(ErrorKind::Io, (outDir / setName).string(), "cannot move into place: " + ec.message());
  syncDirectory(outDir);
  replaceSymlink(outDir / kCurrent, setName);
  for (const std::string& n : plain) replaceSymlink(outDir / n, std::string(kCurrent) + "/" + n);
  syncDirectory(outDir);
}

}  // namespace

std::vector<fs::path> publishOutputSet(const fs::path& outDir, const OutputSetOptions& options,
                                       const std::function<std::vector<std::string>(const fs::path& dir)>& stage) {
  std::error_code ec;
  fs::create_directories(outDir, ec);
  if (ec) throwFileError(ErrorKind::Io, outDir.string(), "cannot create the output folder: " + ec.message());
  const FileLock lock(outDir / ".lock", [&] {
    if (options.note) options.note("waiting for another writer to finish in " + outDir.string());
  });
  removeLeftovers(outDir, options.prefix);
  adoptPlainFiles(outDir, options);

  const std::string setName = options.prefix + "-" + newStamp();
  const fs::path staging = outDir / (setName + ".incomplete");
  const fs::path set = outDir / setName;
  std::vector<fs::path> newLinks;  // links this call made, removed again if it fails
  const std::optional<std::string> oldPrevious = linkTarget(outDir / kPrevious);
  std::vector<std::string> names;
  try {
    fs::create_directory(staging, ec);
    if (ec) throwFileError(ErrorKind::Io, staging.string(), "cannot create: " + ec.message());
    try {
      names = stage(staging);
    } catch (const Error& e) {
      // Name the file the user asked for, not its place in the staging folder.
      std::string message = e.what();
      const std::string from = staging.string() + "/";
      if (message.compare(0, from.size(), from) == 0) message = (outDir / message.substr(from.size())).string();
      throw Error(e.kind(), message);
    }
    for (const std::string& n : names)
      if (std::find(options.knownNames.begin(), options.knownNames.end(), n) == options.knownNames.end())
        throw Error(ErrorKind::InvalidInput, "output set: \"" + n + "\" is not one of its known files");
    syncDirectory(staging);
    faultPoint("complete", staging.string());
    fs::rename(staging, set, ec);
    if (ec) throwFileError(ErrorKind::Io, set.string(), "cannot move into place: " + ec.message());
    syncDirectory(outDir);

    // Stable names first: a name new in this set points into `current`, where
    // the old set lacks it, so until the switch it reads as absent, as before.
    for (const std::string& n : names) {
      const std::string target = std::string(kCurrent) + "/" + n;
      if (linkTarget(outDir / n) == target) continue;
      const bool existed = fs::exists(fs::symlink_status(outDir / n, ec));
      replaceSymlink(outDir / n, target);
      if (!existed) newLinks.push_back(outDir / n);
    }
    if (const std::optional<std::string> old = linkTarget(outDir / kCurrent)) replaceSymlink(outDir / kPrevious, *old);
    syncDirectory(outDir);
    faultPoint("switch", (outDir / kCurrent).string());
    replaceSymlink(outDir / kCurrent, setName);  // the switch
  } catch (...) {
    // Not switched: the old set is what readers see; take back what this call added.
    fs::remove_all(staging, ec);
    fs::remove_all(set, ec);
    for (const fs::path& l : newLinks) fs::remove(l, ec);
    try {
      if (oldPrevious) replaceSymlink(outDir / kPrevious, *oldPrevious);
      else
        fs::remove(outDir / kPrevious, ec);
    } catch (const Error&) {
    }
    throw;
  }
  // Switched: from here on nothing fails the bake.
  try {
    syncDirectory(outDir);
  } catch (const Error& e) {
    if (options.note) options.note(std::string("warning: ") + e.what());
  }
  faultPoint("switched", outDir.string(), FaultMode::KillOnly);

  // Names the new set lacks read as absent now; their links can go.
  for (const std::string& n : options.knownNames)
    if (std::find(names.begin(), names.end(), n) == names.end() && isSymlink(outDir / n)) fs::remove(outDir / n, ec);
  removeLeftovers(outDir, options.prefix);
  std::vector<fs::path> written;
  written.reserve(names.size());
  for (const std::string& n : names) written.push_back(outDir / n);
  return written;
}

fs::path resolveOutputSet(const fs::path& dir) {
  if (!isSymlink(dir / kCurrent)) return dir;
  std::error_code ec;
  fs::path resolved = fs::canonical(dir / kCurrent, ec);
  if (ec)
    throwFileError(ErrorKind::Io, (dir / kCurrent).string(),
                   "cannot follow the link to the current files: " + ec.message());
  return resolved;
}

}  // namespace facestyler
