#include "batch/batch_slurm.h"

#include "batch/batch_run.h"
#include "batch/process.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/file_lock.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

namespace facestyler::batch {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Captured {
  Exit exit;
  std::string output;
};

// Runs a scheduler command (searched in PATH) and returns what it printed.
Captured capture(std::vector<std::string> args, const fs::path& out) {
  const fs::path file = metaDir(out) / ("command-" + std::to_string(::getpid()) + ".out");
  { std::ofstream truncate(file, std::ios::trunc); }
  std::string program;
  if (const char* path = std::getenv("PATH")) {
    std::stringstream dirs(path);
    for (std::string dir; std::getline(dirs, dir, ':');) {
      if (dir.empty()) continue;
      if (const std::string candidate = (fs::path(dir) / args[0]).string(); ::access(candidate.c_str(), X_OK) == 0) {
        program = candidate;
        break;
      }
    }
  }
  if (program.empty())
    throw Error(ErrorKind::Io, "batch --slurm: " + args[0] + " is not in PATH (is Slurm's client installed?)");
  const std::string name = args[0];
  args[0] = program;
  const std::optional<Exit> exit = waitChild(startChild(args, file));
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  std::error_code ec;
  fs::remove(file, ec);
  if (!exit) throw Error(ErrorKind::Io, "batch --slurm: lost " + name);
  return {*exit, text.str()};
}

std::string trimmed(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  return s;
}

fs::path slurmRecord(const fs::path& out) { return metaDir(out) / "slurm.json"; }

std::string slurmLog(const fs::path& out, const std::string& array, size_t task) {
  return (metaDir(out) / "logs" / ("slurm-" + array + "_" + std::to_string(task) + ".out")).string();
}

// The results of a run described by a slurm.json record.
std::vector<json> collect(const BatchFile& file, const fs::path& out, const json& record) {
  const std::string run = record.value("run", "");
  std::map<size_t, std::string> arrayOf;
  for (const json& a : record["arrays"])
    for (const json& t : a["tasks"]) arrayOf[t.get<size_t>()] = a["id"].get<std::string>();
  std::vector<json> results;
  for (size_t i = 0; i < file.jobs.size(); ++i) {
    const auto it = arrayOf.find(i);
    if (it == arrayOf.end()) results.push_back(plainResult(file, i, out, run));
    else
      results.push_back(resultOf(file, i, out, run,
                                 "no result from Slurm array task " + it->second + "_" + std::to_string(i) +
                                     " (cancelled, timed out, killed, or still queued); see " +
                                     slurmLog(out, it->second, i)));
  }
  return results;
}

bool finalStatus(const fs::path& out, const std::string& name, const std::string& run) {
  const json s = readStatus(out, name);
  return s.is_object() && s.value("run", "") == run && s.value("state", "running") != "running";
}

}  // namespace

int runSlurm(const BatchFile& file, const fs::path& outDir, const TaskOptions& options, const SlurmOptions& slurm) {
  const fs::path out = fs::absolute(outDir);
  for (const char* sub : {"logs", "status", "locks"}) fs::create_directories(metaDir(out) / sub);
  const FileLock lock(out / ".lock", "in use by another running batch (or bake)");

  // What to submit, by level: array indices are the tasks' numbers.
  std::map<size_t, std::vector<size_t>> levels;
  for (size_t i = 0; i < file.jobs.size(); ++i)
    if (options.force || !isCurrent(file, i, out, taskHash(file, i, options))) levels[file.jobs[i].level].push_back(i);

  const fs::path script = metaDir(out) / "slurm-task.sh";
  std::vector<std::string> task = taskCommand(file, 0, out, options);
  std::string line = "exec";
  for (size_t a = 0; a < task.size(); ++a) {
    if (a > 0 && task[a - 1] == "--task") line += " \"$SLURM_ARRAY_TASK_ID\"";
    else
      line += " " + shellQuote(task[a]);
  }
  writeFileAtomically(script,
                      "#!/bin/sh\n# One Slurm array task of a facestyler batch (written by facestyler batch "
                      "--slurm).\n" +
                          line + "\n");
  ::chmod(script.c_str(), 0755);

  json record = {{"run", options.run}, {"arrays", json::array()}};
  std::string previous;
  std::vector<std::string> ids;
  for (const auto& [level, tasks] : levels) {
    std::string list;
    for (size_t t : tasks) list += (list.empty() ? "" : ",") + std::to_string(t);
    if (slurm.arrayMax > 0) list += "%" + std::to_string(slurm.arrayMax);
    std::vector<std::string> args{"sbatch",
                                  "--parsable",
                                  "--job-name=facestyler-batch-" + std::to_string(level),
                                  "--array=" + list,
                                  "--output=" + (metaDir(out) / "logs" / "slurm-%A_%a.out").string(),
                                  "--chdir=" + out.string()};
    if (!slurm.partition.empty()) args.push_back("--partition=" + slurm.partition);
    if (!slurm.time.empty()) args.push_back("--time=" + slurm.time);
    if (!previous.empty()) args.push_back("--dependency=afterany:" + previous);
    args.push_back(script.string());
    const Captured c = capture(args, out);
    const std::string id = trimmed(c.output.substr(0, c.output.find(';')));
    if (c.exit.code != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
      throw Error(ErrorKind::Io, "batch --slurm: sbatch refused the array for level " + std::to_string(level) + " (" +
                                     c.exit.describe() + "): " + trimmed(c.output));
    record["arrays"].push_back({{"id", id}, {"level", level}, {"tasks", tasks}});
    previous = id;
    ids.push_back(id);
  }
  writeFileAtomically(slurmRecord(out), record.dump(2) + "\n");
  size_t submitted = 0;
  std::string idList;
  for (const json& a : record["arrays"]) submitted += a["tasks"].size();
  for (const std::string& id : ids) idList += (idList.empty() ? "" : ",") + id;
  std::fprintf(stderr, "batch: %zu of %zu jobs submitted to Slurm%s%s\n", submitted, file.jobs.size(),
               ids.empty() ? " (all are up to date)" : " as job arrays ", idList.c_str());
  if (!slurm.wait) {
    std::fprintf(stderr,
                 "batch: `squeue -j %s` shows them; `facestyler batch %s -o %s --summary` writes the summary "
                 "once they are done\n",
                 idList.c_str(), file.path.string().c_str(), out.string().c_str());
    return 0;
  }

  const double start = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  BatchProgress progress(file.jobs.size());
  std::set<size_t> seen;
  for (size_t i = 0; i < file.jobs.size(); ++i)
    if (!std::any_of(levels.begin(), levels.end(),
                     [&](const auto& l) { return std::find(l.second.begin(), l.second.end(), i) != l.second.end(); })) {
      seen.insert(i);
      progress.finished(file.jobs[i].name, "skipped", 0.0);
    }
  while (!ids.empty()) {
    for (size_t i = 0; i < file.jobs.size(); ++i) {
      if (seen.count(i) || !finalStatus(out, file.jobs[i].name, options.run)) continue;
      seen.insert(i);
      const json s = readStatus(out, file.jobs[i].name);
      progress.finished(file.jobs[i].name, s.value("state", "failed"), s.value("seconds", 0.0));
    }
    const Captured q = capture({"squeue", "--noheader", "--format=%i", "--jobs=" + idList}, out);
    if (q.exit.code != 0 || trimmed(q.output).empty()) break;  // none left (or forgotten by the controller)
    progress.draw();
    // Each poll reads every status file: with thousands of jobs on a shared
    // filesystem, poll less often (0.5 s, up to 10 s at 20,000 jobs).
    std::this_thread::sleep_for(std::chrono::milliseconds(std::clamp<size_t>(file.jobs.size() / 2, 500, 10000)));
  }
  progress.end();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count() - start;
  json run = {{"run", options.run}, {"where", "slurm"}, {"arrays", record["arrays"]}, {"wall_seconds", wall}};
  return writeSummary(file, out, collect(file, out, record), run);
}

int summariseSlurm(const BatchFile& file, const fs::path& outDir) {
  const fs::path out = fs::absolute(outDir);
  std::ifstream in(slurmRecord(out), std::ios::binary);
  if (!in) throwFileError(ErrorKind::Io, slurmRecord(out).string(), "no Slurm run recorded here (batch --slurm)");
  const json record = json::parse(in, nullptr, false);
  if (record.is_discarded() || !record.contains("arrays") || !record["arrays"].is_array())
    throwFileError(ErrorKind::Format, slurmRecord(out).string(), "is not a Slurm run record");
  json run = {{"run", record.value("run", "")}, {"where", "slurm"}, {"arrays", record["arrays"]}};
  return writeSummary(file, out, collect(file, out, record), run);
}

void writeK8sManifest(const BatchFile& file, const fs::path& outDir, const TaskOptions& options,
                      const fs::path& manifest, const std::string& image, unsigned parallelism) {
  const fs::path out = fs::absolute(outDir);
  std::map<size_t, std::pair<size_t, size_t>> levels;  // level -> first task, count
  for (size_t i = 0; i < file.jobs.size(); ++i) {
    auto [it, added] = levels.try_emplace(file.jobs[i].level, i, 0);
    it->second.second++;
  }
  std::vector<std::string> task = taskCommand(file, 0, out, options);
  task[0] = "facestyler";  // the image's
  std::ostringstream y;
  y << "# facestyler batch " << file.path.string() << " as Kubernetes Indexed Jobs (written by batch --k8s-manifest).\n"
    << "# One Job per dependency level; apply each after the one before has completed:\n"
    << "#   kubectl apply -f MANIFEST -l facestyler-batch-level=0 && kubectl wait --for=condition=complete "
       "job/facestyler-batch-level-0 --timeout=24h\n"
    << "# then level 1, and so on. Each index runs `facestyler batch --task K`, which skips jobs that are up\n"
    << "# to date, so a Job can be deleted and applied again to redo only what failed.\n"
    << "# The jobs file and " << out.string() << " must be on the volume 'shared' at the same paths.\n";
  for (const auto& [level, range] : levels) {
    std::string command;
    for (size_t a = 0; a < task.size(); ++a) {
      if (a > 0 && task[a - 1] == "--task")
        command += " \"$((" + std::to_string(range.first) + " + JOB_COMPLETION_INDEX))\"";
      else
        command += (a ? " " : "") + shellQuote(task[a]);
    }
    json cmd = json::array({"sh", "-c", "exec " + command});
    y << "---\napiVersion: batch/v1\nkind: Job\nmetadata:\n  name: facestyler-batch-level-" << level
      << "\n  labels:\n    facestyler-batch-level: \"" << level << "\"\nspec:\n  completionMode: Indexed\n"
      << "  completions: " << range.second << "\n  parallelism: " << std::min<size_t>(parallelism, range.second)
      << "\n  backoffLimit: " << range.second << "\n  template:\n    spec:\n      restartPolicy: Never\n"
      << "      containers:\n        - name: facestyler\n          image: " << json(image).dump() << "\n"
      << "          command: " << cmd.dump() << "\n"
      << "          volumeMounts:\n            - name: shared\n              mountPath: "
      << json(out.parent_path().string()).dump() << "\n"
      << "      volumes:\n        - name: shared\n          persistentVolumeClaim:\n            claimName: "
         "facestyler-shared\n";
  }
  writeFileAtomically(manifest, y.str());
}

}  // namespace facestyler::batch
