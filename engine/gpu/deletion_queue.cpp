#include "gpu/deletion_queue.h"

namespace facestyler::gpu {

void DeletionQueue::defer(uint32_t frame, std::function<void()> destroy) {
  slots_[frame % slots_.size()].push_back(std::move(destroy));
}

void DeletionQueue::collect(uint32_t frame) {
  auto& slot = slots_[frame % slots_.size()];
  // Destroy newest first, like stack unwinding.
  for (auto it = slot.rbegin(); it != slot.rend(); ++it) (*it)();
  slot.clear();
}

void DeletionQueue::collectAll() {
  for (uint32_t i = 0; i < slots_.size(); ++i) collect(i);
}

size_t DeletionQueue::pending() const {
  size_t n = 0;
  for (const auto& slot : slots_) n += slot.size();
  return n;
}

}  // namespace facestyler::gpu
