// The GPU context every stage receives: instance (with validation when asked),
// the selected device and its queue, and a way to run one-off command buffers
// (uploads, bakes, readbacks) to completion. It knows nothing of windows: a
// windowed host makes the instance and its surface itself (and owns both),
// then hands them here to pick a device that presents to that surface.
#pragma once

#include "gpu/command_pool.h"
#include "gpu/device.h"
#include "gpu/instance.h"
#include "gpu/pipeline_cache.h"
#include "gpu/sync.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace facestyler::gpu {

struct ContextOptions {
  InstanceOptions instance;
  std::string device;  // index or part of the name; empty = FACESTYLER_DEVICE or the best device
  std::vector<std::string> deviceExtensions;
  // A device must present to this surface (a windowed host's; it keeps ownership).
  VkSurfaceKHR presentTo = VK_NULL_HANDLE;
  // A pipeline cache kept on disk (gpu/pipeline_cache.h); its notes go to `note`.
  bool diskPipelineCache = true;
  CacheNote note;
};

class Context {
public:
  explicit Context(const ContextOptions& options = {});
  // On an instance the caller made and keeps (options.instance is unused):
  // the caller destroys its surface, then the instance, after this context.
  Context(Instance& instance, const ContextOptions& options);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  Instance& instance() { return *instance_; }
  const Device& device() const { return *device_; }
  VkDevice vkDevice() const { return device_->get(); }
  ValidationLog& validationLog() { return instance_->validationLog(); }
  // For every pipeline this context's users create.
  VkPipelineCache pipelineCache() const { return pipelineCache_->get(); }
  const PipelineCache& pipelineCacheState() const { return *pipelineCache_; }

  // Records with `record`, submits, waits. For set-up work, not per frame.
  void immediate(const std::function<void(VkCommandBuffer)>& record);

private:
  void create(const ContextOptions& options);
  std::unique_ptr<Instance> ownedInstance_;
  Instance* instance_ = nullptr;
  std::unique_ptr<Device> device_;
  std::unique_ptr<PipelineCache> pipelineCache_;
  CommandPool pool_;
  Fence fence_;
};

}  // namespace facestyler::gpu
