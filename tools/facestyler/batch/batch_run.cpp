#include "batch/batch_run.h"

#include "batch/process.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/file_lock.h"
#include "core/version.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <sstream>

namespace facestyler::batch {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string clock(double seconds) {
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

}  // namespace

std::string newRunId() { return utcNow("%Y%m%d-%H%M%S") + "-" + std::to_string(::getpid()); }

std::vector<std::string> taskCommand(const BatchFile& file, size_t index, const fs::path& out,
                                     const TaskOptions& options) {
  std::vector<std::string> args{selfPath().string()};
  if (!options.device.empty()) args.insert(args.end(), {"--device", options.device});
  if (options.validate) args.emplace_back("--validate");
  args.insert(args.end(), {"batch", file.path.string(), "-o", fs::absolute(out).string(), "--task",
                           std::to_string(index), "--run", options.run});
  if (options.force) args.emplace_back("--force");
  return args;
}

BatchProgress::BatchProgress(size_t total) : total_(total), started_(nowSeconds()), tty_(::isatty(STDERR_FILENO)) {}

void BatchProgress::finished(const std::string& name, const std::string& state, double seconds) {
  (state == "failed" ? failed_ : state == "skipped" ? skipped_ : done_)++;
  if (!tty_) {
    std::fprintf(stderr, "batch: [%zu/%zu] %s %s (%.1f s)\n", done_ + failed_ + skipped_, total_, name.c_str(),
                 state.c_str(), seconds);
    return;
  }
  draw();
}

void BatchProgress::draw() {
  if (!tty_) return;
  const size_t finished = done_ + failed_ + skipped_, left = total_ - finished;
  const size_t worked = done_ + failed_;
  const double elapsed = nowSeconds() - started_;
  std::string eta = "--:--";
  if (worked > 0 && left > 0) eta = clock(elapsed / double(worked) * double(left));
  if (left == 0) eta = "0:00";
  const int width = 30;
  const int filled = total_ ? int(std::lround(double(finished) / double(total_) * width)) : width;
  std::fprintf(stderr, "\r[%.*s%*s] %zu done, %zu failed, %zu skipped, %zu left, ETA %s, %s elapsed ", filled,
               "##############################", width - filled, "", done_, failed_, skipped_, left, eta.c_str(),
               clock(elapsed).c_str());
  std::fflush(stderr);
}

void BatchProgress::end() {
  if (tty_) std::fprintf(stderr, "\n");
}

json resultOf(const BatchFile& file, size_t index, const fs::path& out, const std::string& run,
              const std::string& missing) {
  const Job& job = file.jobs[index];
  json status = readStatus(out, job.name);
  const bool ours =
      status.is_object() && status.value("run", "") == run && status.contains("state") && status["state"] != "running";
  return ours ? status : plainResult(file, index, out, run, missing);
}

json plainResult(const BatchFile& file, size_t index, const fs::path& out, const std::string& run,
                 const std::string& error) {
  const Job& job = file.jobs[index];
  json outputs = json::array();
  if (error.empty())
    for (const std::string& f : jobOutputs(job))
      if (fs::exists(out / job.name / f)) outputs.push_back((out / job.name / f).string());
  json result = {{"name", job.name},   {"kind", toString(job.kind)},
                 {"line", job.line},   {"task", index},
                 {"run", run},         {"state", error.empty() ? "skipped" : "failed"},
                 {"seconds", 0.0},     {"max_rss_kb", 0},
                 {"outputs", outputs}, {"log", logPath(out, job.name).string()}};
  if (!error.empty()) result["error"] = error;
  return result;
}

int runLocal(const BatchFile& file, const fs::path& out, const TaskOptions& options, unsigned workers) {
  fs::create_directories(metaDir(out) / "logs");
  const FileLock lock(out / ".lock", "in use by another running batch (or bake)");
  const double start = nowSeconds();
  const size_t n = file.jobs.size();
  enum class State { Waiting, Running, Finished };
  std::vector<State> state(n, State::Waiting);
  std::vector<std::string> outcome(n);  // done, skipped, failed
  std::vector<json> results(n);
  std::map<pid_t, size_t> running;
  BatchProgress progress(n);

  const auto settle = [&](size_t i, json result) {
    state[i] = State::Finished;
    outcome[i] = result.value("state", "failed");
    progress.finished(file.jobs[i].name, outcome[i], result.value("seconds", 0.0));
    results[i] = std::move(result);
  };
  // Up-to-date jobs are skipped here, without a process each.
  for (size_t i = 0; i < n && !options.force; ++i) {
    if (isCurrent(file, i, out, taskHash(file, i, options))) settle(i, plainResult(file, i, out, options.run));
  }
  while (true) {
    for (size_t i = 0; i < n && running.size() < workers; ++i) {
      if (state[i] != State::Waiting) continue;
      const std::optional<size_t> dep = file.jobs[i].needs;
      if (dep && state[*dep] != State::Finished) continue;
      if (dep && outcome[*dep] == "failed") {
        settle(i, resultOf(file, i, out, options.run, "not run: its head job '" + file.jobs[*dep].name + "' failed"));
        continue;
      }
      const fs::path log = logPath(out, file.jobs[i].name);
      { std::ofstream truncate(log, std::ios::trunc); }
      running[startChild(taskCommand(file, i, out, options), log)] = i;
      state[i] = State::Running;
    }
    if (running.empty()) break;
    const std::optional<Exit> exit = waitChild(-1);
    if (!exit) break;
    const auto it = running.find(exit->pid);
    if (it == running.end()) continue;
    const size_t i = it->second;
    running.erase(it);
    json result = resultOf(file, i, out, options.run,
                           "its task process ended (" + exit->describe() + ") without a result; see " +
                               logPath(out, file.jobs[i].name).string());
    if (exit->maxRssKb > result.value("max_rss_kb", 0L)) result["max_rss_kb"] = exit->maxRssKb;
    settle(i, std::move(result));
  }
  progress.end();
  const json run = {
      {"run", options.run}, {"where", "local"}, {"workers", workers}, {"wall_seconds", nowSeconds() - start}};
  return writeSummary(file, out, results, run);
}

int writeSummary(const BatchFile& file, const fs::path& out, const std::vector<json>& results, json run) {
  std::map<std::string, int> counts{{"done", 0}, {"skipped", 0}, {"failed", 0}};
  double cpuSeconds = 0;
  long peakRss = 0;
  for (const json& r : results) {
    counts[r.value("state", "failed")]++;
    cpuSeconds += r.value("seconds", 0.0);
    peakRss = std::max(peakRss, r.value("max_rss_kb", 0L));
  }
  run["generator"] = std::string(kProgramName) + " " + std::string(kVersion);
  run["jobs_file"] = file.path.string();
  run["output"] = fs::absolute(out).string();
  run["counts"] = counts;
  run["job_seconds"] = cpuSeconds;
  run["peak_rss_mb"] = double(peakRss) / 1024.0;
  json summary = run;
  summary["jobs"] = results;
  writeFileAtomically(out / "batch.json", summary.dump(2) + "\n");

  std::ostringstream table;
  size_t nameWidth = 4;
  for (const json& r : results) nameWidth = std::max(nameWidth, r.value("name", "").size());
  char line[512];
  std::snprintf(line, sizeof line, "%-*s  %-6s  %-7s  %8s  %7s  %s\n", int(nameWidth), "job", "kind", "status",
                "time s", "RSS MB", "output / error");
  table << line;
  for (const json& r : results) {
    const std::string state = r.value("state", "failed");
    std::string what;
    if (state == "failed") {
      what = r.value("error", "");
    } else {
      const json& outputs = r.contains("outputs") ? r["outputs"] : json::array();
      what = outputs.empty() ? "" : outputs[0].get<std::string>();
      if (outputs.size() > 1) what += " (+" + std::to_string(outputs.size() - 1) + ")";
    }
    std::snprintf(line, sizeof line, "%-*s  %-6s  %-7s  %8.1f  %7.0f  ", int(nameWidth), r.value("name", "").c_str(),
                  r.value("kind", "").c_str(), state.c_str(), r.value("seconds", 0.0),
                  double(r.value("max_rss_kb", 0L)) / 1024.0);
    table << line << what << "\n";
  }
  std::snprintf(line, sizeof line, "%d done, %d skipped (up to date), %d failed; %.1f s wall, %.1f s in jobs\n",
                counts["done"], counts["skipped"], counts["failed"], run.value("wall_seconds", 0.0), cpuSeconds);
  table << line;
  writeFileAtomically(out / "batch.txt", table.str());
  std::fputs(table.str().c_str(), stdout);
  std::fflush(stdout);
  return counts["failed"] == 0 ? 0 : 1;
}

}  // namespace facestyler::batch
