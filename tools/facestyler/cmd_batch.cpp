// facestyler batch: many heads, videos and exports from one JSON-lines file,
// here (--jobs N) or as Slurm job arrays (--slurm), resumable (docs/batch.md).
#include "batch/batch_jobs.h"
#include "batch/batch_run.h"
#include "batch/batch_slurm.h"
#include "batch/batch_task.h"
#include "commands.h"
#include "core/error.h"

#include <memory>
#include <thread>

namespace facestyler::cli {

namespace {

struct BatchArgs {
  std::string jobs, output;
  unsigned workers = 0;
  bool force = false;
  bool slurm = false;
  batch::SlurmOptions slurmOptions;
  bool summary = false;
  std::string k8sManifest, k8sImage = "facestyler:latest";
  int task = -1;
  std::string run;
};

int runBatch(const GlobalOptions& global, const BatchArgs& a) {
  const batch::BatchFile file = batch::readBatchFile(a.jobs);  // every line checked before any work
  const std::filesystem::path out = std::filesystem::absolute(a.output);
  batch::TaskOptions options;
  options.device = global.device;
  options.validate = global.validation;
  options.force = a.force;
  options.run = a.run.empty() ? batch::newRunId() : a.run;
  if (a.task >= 0) {
    if (size_t(a.task) >= file.jobs.size())
      throw Error(ErrorKind::InvalidInput, "--task " + std::to_string(a.task) + ": " + a.jobs + " holds " +
                                               std::to_string(file.jobs.size()) + " jobs (tasks 0 to " +
                                               std::to_string(file.jobs.size() - 1) + ")");
    return batch::runTask(file, size_t(a.task), out, options);
  }
  if (!a.k8sManifest.empty()) {
    const unsigned parallel = a.workers ? a.workers : 100;
    batch::writeK8sManifest(file, out, options, a.k8sManifest, a.k8sImage, parallel);
    std::printf("wrote %s: %zu jobs as Kubernetes Indexed Jobs\n", a.k8sManifest.c_str(), file.jobs.size());
    return 0;
  }
  if (a.summary) return batch::summariseSlurm(file, out);
  if (a.slurm) return batch::runSlurm(file, out, options, a.slurmOptions);
  const unsigned workers = a.workers ? a.workers : std::max(1u, std::thread::hardware_concurrency());
  return batch::runLocal(file, out, options, workers);
}

}  // namespace

Command addBatchCommand(CLI::App& app, const GlobalOptions& global) {
  auto a = std::make_shared<BatchArgs>();
  CLI::App* sub = app.add_subcommand(
      "batch", "Run a JSON-lines file of head, say and export jobs, here or on Slurm; reruns redo only what changed");
  sub->add_option("jobs", a->jobs, "Jobs file: one JSON object per line (docs/batch.md)")->required();
  sub->add_option("-o,--output", a->output, "Output folder: OUT/<job name>/ per job, OUT/batch.json")->required();
  sub->add_option("--jobs", a->workers, "Jobs at once on this machine (default: the cores)")
      ->check(CLI::Range(1, 1024));
  sub->add_flag("--force", a->force, "Redo every job, even those whose output is up to date");
  sub->add_flag("--slurm", a->slurm,
                "Submit the jobs as Slurm job arrays (sbatch --array) instead of running them here");
  sub->add_option("--partition", a->slurmOptions.partition, "Slurm partition (with --slurm)");
  sub->add_option("--time", a->slurmOptions.time, "Slurm time limit per job, e.g. 00:30:00 (with --slurm)");
  sub->add_option("--array-max", a->slurmOptions.arrayMax, "At most this many array tasks at once (with --slurm)")
      ->check(CLI::Range(1, 1000000));
  sub->add_flag("--wait", a->slurmOptions.wait, "Wait for the Slurm arrays, then write the summary (with --slurm)");
  sub->add_flag("--summary", a->summary, "Write the summary of the last --slurm run from its tasks' results");
  sub->add_option("--k8s-manifest", a->k8sManifest,
                  "Write a Kubernetes Indexed Job manifest for the jobs, run nothing");
  sub->add_option("--k8s-image", a->k8sImage, "Container image in the manifest")->capture_default_str();
  sub->add_option("--task", a->task, "Run only job K (0-based, in level order): what each array task runs")
      ->check(CLI::Range(0, 1000000))
      ->group("");
  sub->add_option("--run", a->run, "The run a --task belongs to")->group("");
  sub->get_option("--partition")->needs(sub->get_option("--slurm"));
  sub->get_option("--time")->needs(sub->get_option("--slurm"));
  sub->get_option("--array-max")->needs(sub->get_option("--slurm"));
  sub->get_option("--wait")->needs(sub->get_option("--slurm"));
  sub->get_option("--slurm")->excludes(sub->get_option("--summary"));
  sub->footer(
      "Examples:\n  facestyler batch jobs.jsonl -o heads/ --jobs 2\n  facestyler batch jobs.jsonl -o heads/ --slurm "
      "--wait");
  return {sub, [&global, a] { return runBatch(global, *a); }};
}

}  // namespace facestyler::cli
