// One batch job, run as its own process: `facestyler batch JOBS -o OUT --task K`,
// the same on this machine and as a Slurm array task. Its files:
//
//   OUT/<name>/...                  the job's outputs, each written atomically
//   OUT/<name>/batch-job.json       the record: the hash of what they were made from, written last
//   OUT/.batch/status/<name>.json   this run's result: running, done, skipped or failed (why, time, memory)
//   OUT/.batch/logs/<name>.log      what the job's commands printed
//   OUT/.batch/locks/<name>.lock    flock(2): one process per job at a time
#pragma once

#include "batch/batch_jobs.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace facestyler::batch {

struct TaskOptions {
  std::string device;     // --device, passed on to the job's commands
  bool validate = false;  // --validate, passed on
  bool force = false;     // run even if the record says the output is current
  std::string run;        // the run this task belongs to (recorded in its status)
};

// OUT/.batch/... paths.
std::filesystem::path metaDir(const std::filesystem::path& out);
std::filesystem::path logPath(const std::filesystem::path& out, const std::string& name);
std::filesystem::path statusPath(const std::filesystem::path& out, const std::string& name);

// The hash `jobHash` gives, with the options that shape every output.
std::string taskHash(const BatchFile& file, size_t index, const TaskOptions& options);

// True if OUT/<name>/batch-job.json holds `hash` and every output is there.
bool isCurrent(const BatchFile& file, size_t index, const std::filesystem::path& out, const std::string& hash);

// Runs job `index`: skips it when current (unless forced), else runs its
// commands as child processes and records the result. Returns 0 when the job
// is done or skipped, 1 when it failed (the status file says why).
int runTask(const BatchFile& file, size_t index, const std::filesystem::path& out, const TaskOptions& options);

// The status file of job `index`, or a null json when there is none.
nlohmann::json readStatus(const std::filesystem::path& out, const std::string& name);

// The time now in UTC, as strftime(3) writes it with `format`.
std::string utcNow(const char* format);

// A one-line reason from a log: its last "facestyler: ..." line, else its last line.
std::string lastError(const std::filesystem::path& log);

}  // namespace facestyler::batch
