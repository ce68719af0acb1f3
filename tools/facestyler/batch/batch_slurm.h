// facestyler batch on a cluster: Slurm job arrays (sbatch --array), one
// array per dependency level, each task `facestyler batch --task K` on a
// shared folder; and a Kubernetes Indexed Job manifest for the same. The
// scheduler is the cluster's: this only submits, waits and summarises.
#pragma once

#include "batch/batch_jobs.h"
#include "batch/batch_task.h"

#include <filesystem>
#include <string>

namespace facestyler::batch {

struct SlurmOptions {
  std::string partition;  // --partition
  std::string time;       // --time (per array task)
  unsigned arrayMax = 0;  // --array-max: at most this many tasks of an array at once (0: no limit)
  bool wait = false;      // wait for the arrays, then write the summary
};

// Submits the jobs that are not current (all of them with --force) and holds
// OUT/.lock while it submits and waits. Returns the exit code: with wait, 0
// if every job succeeded; without, 0 once submitted.
int runSlurm(const BatchFile& file, const std::filesystem::path& out, const TaskOptions& options,
             const SlurmOptions& slurm);

// The summary of the last Slurm run on OUT (OUT/.batch/slurm.json), from its
// tasks' status files: for a run submitted without --wait.
int summariseSlurm(const BatchFile& file, const std::filesystem::path& out);

// A Kubernetes manifest: one Indexed Job per dependency level, each index
// running `facestyler batch --task K` on a shared volume.
void writeK8sManifest(const BatchFile& file, const std::filesystem::path& out, const TaskOptions& options,
                      const std::filesystem::path& manifest, const std::string& image, unsigned parallelism);

}  // namespace facestyler::batch
