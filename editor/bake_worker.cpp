#include "bake_worker.h"

#include "core/error.h"
#include "gpu/context.h"

#include <chrono>

namespace facestyler::editor {

BakeWorker::BakeWorker(gpu::Instance& instance, const GenericHead& generic, std::string device)
    : instance_(instance), generic_(generic), device_(std::move(device)), thread_([this] { run(); }) {}

BakeWorker::~BakeWorker() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void BakeWorker::submit(BakeJob job) {
  {
    const std::lock_guard lock(mutex_);
    pending_ = std::move(job);
  }
  wake_.notify_all();
}

std::optional<BakeOutcome> BakeWorker::take() {
  const std::lock_guard lock(mutex_);
  return std::exchange(done_, std::nullopt);
}

bool BakeWorker::busy() const {
  const std::lock_guard lock(mutex_);
  return running_ || pending_.has_value();
}

std::pair<std::string, double> BakeWorker::progress() const {
  const std::lock_guard lock(mutex_);
  return {stage_, fraction_};
}

void BakeWorker::run() {
  std::unique_ptr<gpu::Context> ctx;  // made on the first bake, on this thread
  for (;;) {
    BakeJob job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || pending_.has_value(); });
      if (stop_) return;
      job = std::move(*pending_);
      pending_.reset();
      running_ = true;
      stage_ = "start";
      fraction_ = 0;
    }
    BakeOutcome outcome;
    outcome.id = job.id;
    const auto start = std::chrono::steady_clock::now();
    try {
      if (!ctx) {
        gpu::ContextOptions options;
        options.device = device_;
        ctx = std::make_unique<gpu::Context>(instance_, options);
      }
      job.request.options.progress = [this](const std::string& stage, double f) {
        const std::lock_guard lock(mutex_);
        stage_ = stage;
        fraction_ = f;
      };
      outcome.baked = bakeHead(*ctx, generic_, job.request);
    } catch (const std::exception& e) {
      outcome.error = e.what();
    }
    outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::lock_guard lock(mutex_);
    done_ = std::move(outcome);
    running_ = false;
  }
}

}  // namespace facestyler::editor
