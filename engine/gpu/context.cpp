#include "gpu/context.h"

#include "gpu/check.h"

namespace facestyler::gpu {

Context::Context(const ContextOptions& options)
    : ownedInstance_(std::make_unique<Instance>(options.instance)), instance_(ownedInstance_.get()) {
  create(options);
}

Context::Context(Instance& instance, const ContextOptions& options) : instance_(&instance) { create(options); }

void Context::create(const ContextOptions& options) {
  try {
    const PhysicalDeviceInfo physical = selectPhysicalDevice(
        instance_->get(), deviceRequestFromEnvironment(options.device), options.deviceExtensions, options.presentTo);
    device_ = std::make_unique<Device>(physical, options.deviceExtensions);
    pipelineCache_ = std::make_unique<PipelineCache>(*device_, options.diskPipelineCache, options.note);
    pool_ = createCommandPool(device_->get(), device_->queueFamily(), VK_COMMAND_POOL_CREATE_TRANSIENT_BIT);
    fence_ = createFence(device_->get(), false);
  } catch (...) {
    pipelineCache_.reset();
    device_.reset();
    throw;
  }
}

Context::~Context() {
  fence_.reset();
  pool_.reset();
  pipelineCache_.reset();  // saved to disk
  device_.reset();
}

void Context::immediate(const std::function<void(VkCommandBuffer)>& record) {
  FS_VK_CHECK(vkResetCommandPool(device_->get(), pool_.get(), 0));
  VkCommandBuffer cmd = allocateCommandBuffer(device_->get(), pool_.get());
  beginOneTime(cmd);
  record(cmd);
  end(cmd);
  submit(device_->queue(), cmd, fence_.get());
  waitFence(device_->get(), fence_.get());
  VkFence fence = fence_.get();
  FS_VK_CHECK(vkResetFences(device_->get(), 1, &fence));
  vkFreeCommandBuffers(device_->get(), pool_.get(), 1, &cmd);
}

}  // namespace facestyler::gpu
