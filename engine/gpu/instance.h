// The VkInstance, and with it the optional validation layer and the
// debug-utils messenger that feeds a ValidationLog.
#pragma once

#include "gpu/validation_log.h"

#include <vulkan/vulkan.h>

#include <memory>
#include <string>
#include <vector>

namespace facestyler::gpu {

struct InstanceOptions {
  bool validation = false;      // enable VK_LAYER_KHRONOS_validation + messenger
  bool syncValidation = false;  // also synchronization validation (implies validation)
  std::vector<std::string> extensions;  // e.g. the window system's surface extensions
};

// Reads FACESTYLER_VALIDATION=1 and FACESTYLER_SYNC_VALIDATION=1 into options.
InstanceOptions instanceOptionsFromEnvironment(InstanceOptions base = {});

class Instance {
public:
  // Throws Error(NoVulkan) when no loader/driver answers, Error(MissingFeature)
  // when validation was asked for but the layer is not installed.
  explicit Instance(const InstanceOptions& options);
  ~Instance();
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  VkInstance get() const { return instance_; }
  bool validationEnabled() const { return messenger_ != VK_NULL_HANDLE; }
  ValidationLog& validationLog() { return *log_; }
  const ValidationLog& validationLog() const { return *log_; }

private:
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  std::unique_ptr<ValidationLog> log_ = std::make_unique<ValidationLog>();
};

}  // namespace facestyler::gpu
