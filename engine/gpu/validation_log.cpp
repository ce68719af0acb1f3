#include "gpu/validation_log.h"

#include <cstdio>

namespace facestyler::gpu {

void ValidationLog::add(std::string message) {
  std::lock_guard lock(mutex_);
  if (echo_) std::fprintf(stderr, "[validation] %s\n", message.c_str());
  messages_.push_back(std::move(message));
}

std::vector<std::string> ValidationLog::messages() const {
  std::lock_guard lock(mutex_);
  return messages_;
}

size_t ValidationLog::count() const {
  std::lock_guard lock(mutex_);
  return messages_.size();
}

void ValidationLog::clear() {
  std::lock_guard lock(mutex_);
  messages_.clear();
}

}  // namespace facestyler::gpu
