// facestyler batch, run here or on a cluster: each job is a task process
// (batch_task.h); this side decides which to run, starts them, shows
// progress, and writes the summary.
#pragma once

#include "batch/batch_jobs.h"
#include "batch/batch_task.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace facestyler::batch {

// A new run's id: time and process, unique per machine.
std::string newRunId();

// The command line of task `index` for this run.
std::vector<std::string> taskCommand(const BatchFile& file, size_t index, const std::filesystem::path& out,
                                     const TaskOptions& options);

// Runs every job on this machine, at most `workers` at once, each as its own
// process, in dependency order; holds OUT/.lock meanwhile. Returns the exit
// code: 0 if every job succeeded (done or skipped), else 1.
int runLocal(const BatchFile& file, const std::filesystem::path& out, const TaskOptions& options, unsigned workers);

// A job's result in one run with no process of its own: skipped (up to date,
// its outputs as they are), or failed with `error`.
nlohmann::json plainResult(const BatchFile& file, size_t index, const std::filesystem::path& out,
                           const std::string& run, const std::string& error = {});

// A job's result in one run: its status file when the run wrote it, else a
// failure saying why there is none.
nlohmann::json resultOf(const BatchFile& file, size_t index, const std::filesystem::path& out, const std::string& run,
                        const std::string& missing);

// OUT/batch.json and OUT/batch.txt (the table, also printed on stdout), both
// atomic. Returns 0 if no job failed, else 1.
int writeSummary(const BatchFile& file, const std::filesystem::path& out, const std::vector<nlohmann::json>& results,
                 nlohmann::json run);

// Progress on stderr: a bar with done/failed/remaining and an ETA when stderr
// is a terminal, else one line per finished job.
class BatchProgress {
public:
  explicit BatchProgress(size_t total);
  void finished(const std::string& name, const std::string& state, double seconds);
  void draw();
  void end();

private:
  size_t total_, done_ = 0, failed_ = 0, skipped_ = 0;
  double started_;
  bool tty_;
};

}  // namespace facestyler::batch
