// Per-frame deferred destruction. An object the GPU may still be reading is
// handed to defer() instead of being destroyed; its destructor runs once the
// fence of the frame that last used it has signalled (FrameRing calls
// collect()).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace facestyler::gpu {

class DeletionQueue {
public:
  explicit DeletionQueue(uint32_t frameSlots = 2) : slots_(frameSlots) {}

  // Runs `destroy` when slot `frame` next completes.
  void defer(uint32_t frame, std::function<void()> destroy);

  // Keeps a move-only RAII object alive until slot `frame` completes.
  template <typename T>
  void deferObject(uint32_t frame, T&& object) {
    auto holder = std::make_shared<T>(std::forward<T>(object));
    defer(frame, [holder]() mutable { holder.reset(); });
  }

  // Called when slot `frame`'s fence has signalled.
  void collect(uint32_t frame);
  // Called after vkDeviceWaitIdle.
  void collectAll();
  size_t pending() const;

private:
  std::vector<std::vector<std::function<void()>>> slots_;
};

}  // namespace facestyler::gpu
