// facestyler info: the selected Vulkan device and the limits this engine cares about.
#include "commands.h"
#include "gpu/context.h"

#include <cstdio>
#include <string>

namespace facestyler::cli {
namespace {

std::string version(uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
         std::to_string(VK_API_VERSION_PATCH(v));
}

std::string queueFlags(VkQueueFlags f) {
  std::string s;
  if (f & VK_QUEUE_GRAPHICS_BIT) s += " graphics";
  if (f & VK_QUEUE_COMPUTE_BIT) s += " compute";
  if (f & VK_QUEUE_TRANSFER_BIT) s += " transfer";
  if (f & VK_QUEUE_SPARSE_BINDING_BIT) s += " sparse";
  return s;
}

int runInfo(const GlobalOptions& global, bool all) {
  gpu::ContextOptions options;
  options.instance = gpu::instanceOptionsFromEnvironment({global.validation, false, {}});
  options.device = global.device;
  gpu::Context ctx(options);
  const gpu::PhysicalDeviceInfo& d = ctx.device().info();
  const VkPhysicalDeviceLimits& l = d.properties.limits;
  std::printf("device:              %s (#%u, %s)\n", d.properties.deviceName, d.index,
              gpu::deviceTypeName(d.properties.deviceType));
  std::printf("driver:              %s, %s\n", d.driver.driverName, d.driver.driverInfo);
  std::printf("vulkan:              %s\n", version(d.properties.apiVersion).c_str());
  std::printf("maxImageDimension2D: %u\n", l.maxImageDimension2D);
  std::printf("maxPushConstants:    %u bytes\n", l.maxPushConstantsSize);
  std::printf("memory heaps:\n");
  for (uint32_t i = 0; i < d.memory.memoryHeapCount; ++i)
    std::printf("  heap %u: %.0f MiB%s\n", i, double(d.memory.memoryHeaps[i].size) / (1024.0 * 1024.0),
                (d.memory.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT) ? " device-local" : "");
  std::printf("queue families:\n");
  for (uint32_t i = 0; i < d.queueFamilies.size(); ++i)
    std::printf("  family %u: %u queue(s),%s, timestamp bits %u%s\n", i, d.queueFamilies[i].queueCount,
                queueFlags(d.queueFamilies[i].queueFlags).c_str(), d.queueFamilies[i].timestampValidBits,
                i == d.queueFamily ? " (used)" : "");
  std::printf("timestamps:          %s (period %.3f ns, compute+graphics %s)\n",
              ctx.device().timestampsSupported() ? "supported" : "unsupported", double(l.timestampPeriod),
              l.timestampComputeAndGraphics ? "yes" : "no");
  if (all) {
    std::printf("all devices:\n");
    for (const gpu::PhysicalDeviceInfo& other : gpu::enumeratePhysicalDevices(ctx.instance().get(), {}))
      std::printf("  #%u %s (%s)%s%s\n", other.index, other.properties.deviceName,
                  gpu::deviceTypeName(other.properties.deviceType), other.unsuitable.empty() ? "" : ": ",
                  other.unsuitable.c_str());
  }
  return validationExit(ctx);
}

}  // namespace

struct InfoArgs {
  bool all = false;
};

Command addInfoCommand(CLI::App& app, const GlobalOptions& global) {
  CLI::App* sub = app.add_subcommand("info", "Print the selected Vulkan device, driver and limits");
  auto a = std::make_shared<InfoArgs>();
  sub->add_flag("--all", a->all, "Also list every Vulkan device and why it would be refused");
  sub->footer("Examples:\n  facestyler info\n  facestyler info --all");
  return {sub, [&global, a] { return runInfo(global, a->all); }};
}

}  // namespace facestyler::cli
