#include "batch/batch_hash.h"

#include "core/error.h"
#include "core/output_set.h"
#include "core/version.h"

#include <openssl/evp.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <vector>

namespace facestyler::batch {

namespace fs = std::filesystem;

namespace {
EVP_MD_CTX* evp(void* p) { return static_cast<EVP_MD_CTX*>(p); }
}  // namespace

Sha256::Sha256() : ctx_(EVP_MD_CTX_new()) {
  if (!ctx_ || EVP_DigestInit_ex(evp(ctx_), EVP_sha256(), nullptr) != 1)
    throw Error(ErrorKind::InvalidInput, "SHA-256 is not available (OpenSSL)");
}

Sha256::~Sha256() { EVP_MD_CTX_free(evp(ctx_)); }

void Sha256::add(std::string_view bytes) {
  const std::string length = std::to_string(bytes.size()) + ":";  // framed: "ab"+"c" differs from "a"+"bc"
  EVP_DigestUpdate(evp(ctx_), length.data(), length.size());
  EVP_DigestUpdate(evp(ctx_), bytes.data(), bytes.size());
}

void Sha256::addFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throwFileError(ErrorKind::Io, path.string(), "cannot be opened");
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  add(std::to_string(ec ? 0 : size));
  std::vector<char> buffer(1 << 16);
  while (in.read(buffer.data(), std::streamsize(buffer.size())) || in.gcount() > 0)
    EVP_DigestUpdate(evp(ctx_), buffer.data(), size_t(in.gcount()));
  if (in.bad()) throwFileError(ErrorKind::Io, path.string(), "cannot be read");
}

std::string Sha256::hex() {
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int n = 0;
  EVP_DigestFinal_ex(evp(ctx_), digest.data(), &n);
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < n; ++i) {
    out.push_back(digits[digest[i] >> 4]);
    out.push_back(digits[digest[i] & 15]);
  }
  return out;
}

std::string jobHash(const BatchFile& file, size_t index, const std::string& salt) {
  const Job& job = file.jobs[index];
  Sha256 h;
  h.add("facestyler batch job 1");
  h.add(std::string(kVersion));
  h.add(salt);
  nlohmann::json spec = job.spec;
  spec.erase("name");  // where it goes, not what it is
  h.add(spec.dump());  // keys sorted: the same options hash the same in any order
  for (const fs::path& p : job.photos) h.addFile(p);
  if (!job.textFile.empty()) h.addFile(job.textFile);
  if (!job.fapFile.empty()) h.addFile(job.fapFile);
  if (!job.audioFile.empty()) h.addFile(job.audioFile);
  if (job.needs) h.add(jobHash(file, *job.needs, salt));
  if (!job.headFolder.empty()) {  // a baked head made elsewhere: its files
    const fs::path set = resolveOutputSet(job.headFolder);
    std::vector<fs::path> files;
    for (const fs::directory_entry& e : fs::directory_iterator(set))
      if (e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      h.add(f.filename().string());
      h.addFile(f);
    }
  }
  return h.hex();
}

}  // namespace facestyler::batch
