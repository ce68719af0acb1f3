#include "gpu/pipeline_cache.h"

#include "gpu/check.h"

#include <cstdio>
#include <cstring>

namespace facestyler::gpu {
namespace {

constexpr std::uint64_t kMaxCacheBytes = 512ull << 20;

std::string hex(const std::uint8_t* p, size_t n) {
  std::string s;
  char b[3];
  for (size_t i = 0; i < n; ++i) {
    std::snprintf(b, sizeof b, "%02x", p[i]);
    s += b;
  }
  return s;
}

}  // namespace

std::string PipelineCache::fileName(const VkPhysicalDeviceProperties& p) {
  char ids[32];
  std::snprintf(ids, sizeof ids, "%04x-%04x-", p.vendorID, p.deviceID);
  return "pipelines-" + std::string(ids) + hex(p.pipelineCacheUUID, VK_UUID_SIZE) + ".bin";
}

std::string PipelineCache::whyNotUsable(std::span<const std::byte> data, const VkPhysicalDeviceProperties& p) {
  VkPipelineCacheHeaderVersionOne h{};
  if (data.size() < sizeof h) return "shorter than a pipeline cache header";
  std::memcpy(&h, data.data(), sizeof h);
  if (h.headerVersion != VK_PIPELINE_CACHE_HEADER_VERSION_ONE) return "not a version-one pipeline cache header";
  if (h.headerSize < sizeof h || h.headerSize > data.size()) return "its header size is wrong";
  if (h.vendorID != p.vendorID || h.deviceID != p.deviceID) return "made for another device";
  if (std::memcmp(h.pipelineCacheUUID, p.pipelineCacheUUID, VK_UUID_SIZE) != 0) return "made by another driver build";
  return {};
}

PipelineCache::PipelineCache(const Device& device, bool enabled, CacheNote note)
    : device_(device.get()), name_(fileName(device.info().properties)), enabled_(enabled), note_(std::move(note)) {
  if (enabled_) {
    if (auto bytes = readCacheFile(name_, kMaxCacheBytes, note_)) {
      const std::string why = whyNotUsable(*bytes, device.info().properties);
      if (why.empty())
        loaded_ = std::move(*bytes);
      else if (note_)
        note_("ignoring the pipeline cache " + name_ + ": " + why);
    }
  }
  VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  info.initialDataSize = loaded_.size();
  info.pInitialData = loaded_.empty() ? nullptr : loaded_.data();
  FS_VK_CHECK(vkCreatePipelineCache(device_, &info, nullptr, &cache_));
}

void PipelineCache::save() {
  if (!enabled_ || cache_ == VK_NULL_HANDLE) return;
  size_t size = 0;
  if (vkGetPipelineCacheData(device_, cache_, &size, nullptr) != VK_SUCCESS || size == 0) return;
  std::vector<std::byte> data(size);
  if (vkGetPipelineCacheData(device_, cache_, &size, data.data()) != VK_SUCCESS) return;
  data.resize(size);
  if (data == loaded_) return;
  writeCacheFile(name_, data, note_, "pipelines-");
  loaded_ = std::move(data);
}

PipelineCache::~PipelineCache() {
  save();
  if (cache_ != VK_NULL_HANDLE) vkDestroyPipelineCache(device_, cache_, nullptr);
}

}  // namespace facestyler::gpu
