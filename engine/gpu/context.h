// The GPU context every stage receives: instance (with validation when asked),
// the selected device and its queue, and a way to run one-off command buffers
// (uploads, bakes, readbacks) to completion. It knows nothing of windows: a
// windowed host passes a surface factory and receives presentation support.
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
  // Creates the presentation surface once the instance exists (viewer only).
  std::function<VkSurfaceKHR(VkInstance)> createSurface;
  // A pipeline cache kept on disk (gpu/pipeline_cache.h); its notes go to `note`.
  bool diskPipelineCache = true;
  CacheNote note;
};

class Context {
public:
  explicit Context(const ContextOptions& options = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  Instance& instance() { return *instance_; }
  const Device& device() const { return *device_; }
  VkDevice vkDevice() const { return device_->get(); }
  VkSurfaceKHR surface() const { return surface_; }
  ValidationLog& validationLog() { return instance_->validationLog(); }
  // For every pipeline this context's users create.
  VkPipelineCache pipelineCache() const { return pipelineCache_->get(); }
  const PipelineCache& pipelineCacheState() const { return *pipelineCache_; }

  // Records with `record`, submits, waits. For set-up work, not per frame.
  void immediate(const std::function<void(VkCommandBuffer)>& record);

private:
  std::unique_ptr<Instance> instance_;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  std::unique_ptr<Device> device_;
  std::unique_ptr<PipelineCache> pipelineCache_;
  CommandPool pool_;
  Fence fence_;
};

}  // namespace facestyler::gpu
