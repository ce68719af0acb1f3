// What a batch job's output depends on, as one SHA-256: its options, the
// contents of its input files, and the hash of the job it needs (or the files
// of the baked head it reads). A rerun skips a job whose recorded hash is the
// same and whose outputs are all there.
#pragma once

#include "batch/batch_jobs.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace facestyler::batch {

// Incremental SHA-256 (OpenSSL's EVP), as lower-case hex.
class Sha256 {
public:
  Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  ~Sha256();
  void add(std::string_view bytes);
  // The file's length and contents; the error names the file.
  void addFile(const std::filesystem::path& path);
  std::string hex();

private:
  void* ctx_;  // EVP_MD_CTX
};

// `salt` holds what else shapes every output (the --device asked for).
std::string jobHash(const BatchFile& file, size_t index, const std::string& salt);

}  // namespace facestyler::batch
