#include "gpu/query_pool.h"

#include "gpu/check.h"
#include "gpu/device.h"

#include <array>

namespace facestyler::gpu {

TimestampPool::TimestampPool(const Device& device, uint32_t count) : count_(count) {
  if (!device.timestampsSupported() || count == 0) return;
  periodNs_ = device.limits().timestampPeriod;
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = count;
  VkQueryPool pool = VK_NULL_HANDLE;
  FS_VK_CHECK(vkCreateQueryPool(device.get(), &info, nullptr, &pool));
  pool_ = DeviceHandle<VkQueryPool, vkDestroyQueryPool>(device.get(), pool);
}

void TimestampPool::reset(VkCommandBuffer cmd) {
  if (pool_) vkCmdResetQueryPool(cmd, pool_.get(), 0, count_);
}

void TimestampPool::write(VkCommandBuffer cmd, uint32_t index, VkPipelineStageFlags2 stage) {
  if (pool_) vkCmdWriteTimestamp2(cmd, stage, pool_.get(), index);
}

std::optional<double> TimestampPool::elapsedMs(uint32_t first, uint32_t second) const {
  if (!pool_) return std::nullopt;
  std::array<uint64_t, 2> values{};
  for (uint32_t i = 0; i < 2; ++i) {
    const VkResult r = vkGetQueryPoolResults(pool_.device(), pool_.get(), i == 0 ? first : second, 1,
                                             sizeof(uint64_t), &values[i], sizeof(uint64_t),
                                             VK_QUERY_RESULT_64_BIT);
    if (r == VK_NOT_READY) return std::nullopt;
    FS_VK_CHECK(r);
  }
  return double(values[1] - values[0]) * periodNs_ * 1e-6;
}

}  // namespace facestyler::gpu
