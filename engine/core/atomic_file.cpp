#include "core/atomic_file.h"

#include "core/internal/durable_file.h"
#include "core/error.h"
#include "core/internal/fault_injection.h"

#include <atomic>
#include <system_error>
#include <unistd.h>

namespace facestyler {
namespace {

template <typename Write>
void viaTemporary(const std::filesystem::path& destination, Write&& write) {
  const std::filesystem::path tmp = temporaryPathFor(destination);
  try {
    write(tmp);
    faultPoint("rename", destination.string());
    std::error_code ec;
    std::filesystem::rename(tmp, destination, ec);
    if (ec) throwFileError(ErrorKind::Io, destination.string(), "cannot rename into place: " + ec.message());
    syncDirectory(destination.parent_path());
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
}

}  // namespace

std::filesystem::path temporaryPathFor(const std::filesystem::path& destination) {
  static std::atomic<unsigned> counter{0};
  std::filesystem::path name = "." + destination.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                               std::to_string(counter++) + destination.extension().string();
  return destination.parent_path() / name;
}

void writeAtomically(const std::filesystem::path& destination,
                     const std::function<void(const std::filesystem::path&)>& write) {
  viaTemporary(destination, [&](const std::filesystem::path& tmp) {
    write(tmp);
    syncFile(tmp, destination.string());
  });
}

void writeBytesAtomically(const std::filesystem::path& destination, std::span<const std::byte> bytes) {
  viaTemporary(destination,
               [&](const std::filesystem::path& tmp) { writeBytesDurably(tmp, bytes, destination.string()); });
}

void writeFileAtomically(const std::filesystem::path& destination, std::string_view contents) {
  writeBytesAtomically(destination, std::as_bytes(std::span(contents.data(), contents.size())));
}

FileBatch::~FileBatch() {
  std::error_code ignored;
  for (const auto& f : files_) std::filesystem::remove(f.first, ignored);
}

void FileBatch::write(const std::filesystem::path& destination,
                      const std::function<void(const std::filesystem::path&)>& write) {
  const std::filesystem::path tmp = temporaryPathFor(destination);
  try {
    write(tmp);
  } catch (const Error& e) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    // Name the file the user asked for, not its temporary.
    std::string message = e.what();
    for (size_t at; (at = message.find(tmp.string())) != std::string::npos;)
      message.replace(at, tmp.string().size(), destination.string());
    throw Error(e.kind(), message);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
  files_.emplace_back(tmp, destination);
}

void FileBatch::commit() {
  // What would stop a rename part way (a name taken by a folder) is found before the first.
  for (const auto& f : files_) {
    std::error_code ec;
    if (std::filesystem::is_directory(std::filesystem::symlink_status(f.second, ec)))
      throwFileError(ErrorKind::Io, f.second.string(), "cannot write: a folder has this name");
  }
  for (const auto& [tmp, destination] : files_) {
    faultPoint("rename", destination.string());
    std::error_code ec;
    std::filesystem::rename(tmp, destination, ec);
    if (ec) throwFileError(ErrorKind::Io, destination.string(), "cannot rename into place: " + ec.message());
  }
  for (const auto& f : files_) syncDirectory(f.second.parent_path());
  files_.clear();
}

}  // namespace facestyler
