#include "head/head_cache.h"

#include "core/error.h"

#include <cstring>
#include <fstream>
#include <type_traits>

namespace facestyler {
namespace {

constexpr char kMagic[8] = {'F', 'S', 'G', 'H', 'E', 'A', 'D', '1'};
constexpr std::uint64_t kMaxCacheBytes = 256ull << 20;
constexpr std::uint64_t kMaxElements = 1ull << 26;

class Writer {
public:
  template <typename T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const std::byte*>(&v);
    out_.insert(out_.end(), p, p + sizeof(T));
  }
  template <typename T>
  void array(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    pod(std::uint64_t(v.size()));
    const auto* p = reinterpret_cast<const std::byte*>(v.data());
    out_.insert(out_.end(), p, p + v.size() * sizeof(T));
  }
  void mesh(const TriangleMesh& m) {
    array(m.vertices);
    array(m.indices);
  }
  std::vector<std::byte> finish() {
    pod(fnv1a64(out_));
    return std::move(out_);
  }

private:
  std::vector<std::byte> out_;
};

class Reader {
public:
  explicit Reader(std::span<const std::byte> bytes) : bytes_(bytes) {}
  template <typename T>
  T pod() {
    T v;
    need(sizeof(T), "a field");
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <typename T>
  std::vector<T> array(const char* what) {
    const auto n = pod<std::uint64_t>();
    if (n > kMaxElements) fail(std::string(what) + " has an impossible count");
    need(n * sizeof(T), what);
    std::vector<T> v(n);
    std::memcpy(v.data(), bytes_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return v;
  }
  TriangleMesh mesh(const char* what) {
    TriangleMesh m;
    m.vertices = array<Vertex>(what);
    m.indices = array<std::uint32_t>(what);
    for (const std::uint32_t i : m.indices)
      if (i >= m.vertices.size()) fail(std::string(what) + " indexes past its vertices");
    if (m.indices.size() % 3) fail(std::string(what) + " has a partial triangle");
    return m;
  }
  size_t left() const { return bytes_.size() - pos_; }
  [[noreturn]] static void fail(const std::string& what) { throw Error(ErrorKind::Format, what); }

private:
  void need(std::uint64_t n, const char* what) {
    if (n > left()) fail(std::string("ends inside ") + what);
  }
  std::span<const std::byte> bytes_;
  size_t pos_ = 0;
};

std::string hex(std::uint64_t v) {
  char s[17];
  std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(v));
  return s;
}

}  // namespace

std::vector<std::byte> serializeGenericHead(const GenericHead& h, std::uint64_t key) {
  Writer w;
  w.pod(kMagic);
  w.pod(key);
  w.mesh(h.skin);
  w.array(h.region);
  w.mesh(h.leftEye);
  w.mesh(h.rightEye);
  w.pod(std::int32_t(h.eyeTexture.width));
  w.pod(std::int32_t(h.eyeTexture.height));
  w.array(h.eyeTexture.pixels);
  w.pod(h.fdp);
  w.pod(h.fdpVertex);
  w.pod(h.leftEyeCenter);
  w.pod(h.rightEyeCenter);
  w.mesh(h.bust);
  return w.finish();
}

GenericHead deserializeGenericHead(std::span<const std::byte> bytes, std::uint64_t key) {
  if (bytes.size() < sizeof(kMagic) + 16) Reader::fail("too short");
  std::uint64_t sum;
  std::memcpy(&sum, bytes.data() + bytes.size() - 8, 8);
  const auto body = bytes.first(bytes.size() - 8);
  if (fnv1a64(body) != sum) Reader::fail("its checksum does not match (damaged)");
  Reader r(body);
  const auto magic = r.pod<std::array<char, 8>>();
  if (std::memcmp(magic.data(), kMagic, 8) != 0) Reader::fail("not a Face Styler head cache");
  if (r.pod<std::uint64_t>() != key) throw Error(ErrorKind::InvalidInput, "made by another build or from another file");
  GenericHead h;
  h.skin = r.mesh("the skin");
  h.region = r.array<Region>("the regions");
  if (h.region.size() != h.skin.vertices.size()) Reader::fail("has a region count unlike its vertex count");
  for (const Region g : h.region)
    if (size_t(g) >= kRegionCount) Reader::fail("has an unknown region");
  h.leftEye = r.mesh("the left eye");
  h.rightEye = r.mesh("the right eye");
  const int w = r.pod<std::int32_t>(), ht = r.pod<std::int32_t>();
  h.eyeTexture.pixels = r.array<std::uint8_t>("the eye texture");
  if (w < 0 || ht < 0 || size_t(w) * size_t(ht) * 4 != h.eyeTexture.pixels.size())
    Reader::fail("has an eye texture of the wrong size");
  h.eyeTexture.width = w;
  h.eyeTexture.height = ht;
  h.fdp = r.pod<decltype(h.fdp)>();
  h.fdpVertex = r.pod<decltype(h.fdpVertex)>();
  for (const std::int32_t v : h.fdpVertex)
    if (v != kOffSurface && (v < 0 || size_t(v) >= h.skin.vertices.size())) Reader::fail("has an FDP off its skin");
  h.leftEyeCenter = r.pod<glm::vec3>();
  h.rightEyeCenter = r.pod<glm::vec3>();
  h.bust = r.mesh("the bust");
  if (r.left()) Reader::fail("has bytes past its end");
  return h;
}

GenericHead loadMakeHumanHeadCached(const std::filesystem::path& path, const CacheNote& note) {
  if (!cacheDirectory() || buildId().empty()) return loadMakeHumanHead(path);
  std::vector<std::byte> source;
  {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    std::ifstream in(path, std::ios::binary);
    if (ec || !in || size > kMaxCacheBytes) return loadMakeHumanHead(path);  // it names the problem
    source.resize(size);
    if (!in.read(reinterpret_cast<char*>(source.data()), std::streamsize(size))) return loadMakeHumanHead(path);
  }
  const std::uint64_t key = fnv1a64(std::as_bytes(std::span(buildId())), fnv1a64(source));
  const std::string name = "generic-head-" + hex(key) + ".bin";
  if (const auto bytes = readCacheFile(name, kMaxCacheBytes, note)) {
    try {
      return deserializeGenericHead(*bytes, key);
    } catch (const Error& e) {
      if (note) note("ignoring the cache file " + (*cacheDirectory() / name).string() + ": " + e.what());
    }
  }
  GenericHead head = loadMakeHumanHead(path);
  writeCacheFile(name, serializeGenericHead(head, key), note, "generic-head-");
  return head;
}

}  // namespace facestyler
