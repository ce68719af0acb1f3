// Bakes off the editor's frame loop: a thread with its own device on the
// editor's Vulkan instance (so the window never waits on a bake and no queue
// is shared between threads) calibrates and bakes the head from the points and
// photographs it is handed, and, for a full bake, writes every output exactly
// as `facestyler bake` does. One bake at a time; a request made while one runs
// replaces any request still waiting (only the newest points matter).
#pragma once

#include "pipeline/head_builder.h"

#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace facestyler::gpu {
class Instance;
}

namespace facestyler::editor {

// A bake the editor asks for: the engine's request (points and photographs in
// memory; progress is the worker's) and its number.
struct BakeJob {
  BakeRequest request;
  uint64_t id = 0;
};

struct BakeOutcome {
  uint64_t id = 0;
  std::optional<BakedHead> baked;  // or, on failure:
  std::string error;
  double seconds = 0;
};

class BakeWorker {
public:
  BakeWorker(gpu::Instance& instance, const GenericHead& generic, std::string device);
  ~BakeWorker();
  BakeWorker(const BakeWorker&) = delete;
  BakeWorker& operator=(const BakeWorker&) = delete;

  void submit(BakeJob job);
  // A finished bake, once.
  std::optional<BakeOutcome> take();
  bool busy() const;
  // The running bake's stage and fraction ("bake", 0.6).
  std::pair<std::string, double> progress() const;

private:
  void run();
  gpu::Instance& instance_;
  const GenericHead& generic_;
  std::string device_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<BakeJob> pending_;
  std::optional<BakeOutcome> done_;
  bool running_ = false, stop_ = false;
  std::string stage_;
  double fraction_ = 0;
  std::thread thread_;
};

}  // namespace facestyler::editor
