#include "batch/batch_task.h"

#include "batch/batch_hash.h"
#include "batch/process.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/file_lock.h"

#include <chrono>
#include <ctime>
#include <fstream>
#include <optional>
#include <sstream>

namespace facestyler::batch {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kRecord = "batch-job.json";

fs::path recordPath(const fs::path& out, const std::string& name) { return out / name / kRecord; }

json readJson(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return nullptr;
  json j = json::parse(in, nullptr, false);
  return j.is_discarded() ? json(nullptr) : j;
}

// The commands that make job `index`'s outputs, each a facestyler subcommand line.
std::vector<std::vector<std::string>> commandsFor(const BatchFile& file, size_t index, const fs::path& out) {
  const Job& job = file.jobs[index];
  const json& s = job.spec;
  const fs::path dir = out / job.name;
  const auto opt = [&](std::vector<std::string>& c, const char* key, const char* flag) {
    if (!s.contains(key)) return;
    c.emplace_back(flag);
    c.push_back(s[key].is_string() ? s[key].get<std::string>() : s[key].dump());
  };
  std::vector<std::vector<std::string>> commands;
  switch (job.kind) {
    case JobKind::Head: {
      fs::path project = dir / "project" / "project.fsp";
      if (job.photos.empty()) {
        project = out / file.jobs[*job.needs].name / "project" / "project.fsp";
      } else {
        std::vector<std::string> init{"init", job.photos[0].string(), "-o", project.string()};
        if (job.photos.size() > 1) init.insert(init.end(), {"--left", job.photos[1].string()});
        if (job.photos.size() > 2) init.insert(init.end(), {"--right", job.photos[2].string()});
        opt(init, "face", "--face");
        opt(init, "focal", "--focal");
        if (s.value("orthographic", false)) init.emplace_back("--orthographic");
        if (!s.value("mask", true)) init.emplace_back("--no-mask");
        commands.push_back(init);
      }
      std::vector<std::string> bake{"bake", project.string(), "-o", dir.string()};
      opt(bake, "size", "--size");
      opt(bake, "hair_size", "--hair-size");
      if (!s.value("previews", true)) bake.emplace_back("--no-preview");
      commands.push_back(bake);
      break;
    }
    case JobKind::Say: {
      std::vector<std::string> say{"say", "--head", headFolderOf(file, job, out).string(), "-o",
                                   (dir / "video.mp4").string()};
      if (s.value("fap", false)) say.insert(say.end(), {"--fap", (dir / "speech.fap").string()});
      if (s.value("wav", false)) say.insert(say.end(), {"--wav", (dir / "speech.wav").string()});
      for (const auto& [key, flag] : std::vector<std::pair<const char*, const char*>>{{"voice", "--voice"},
                                                                                      {"rate", "--rate"},
                                                                                      {"fps", "--fps"},
                                                                                      {"emotion", "--emotion"},
                                                                                      {"width", "--width"},
                                                                                      {"height", "--height"}})
        opt(say, key, flag);
      if (!job.audioFile.empty()) say.insert(say.end(), {"--audio", job.audioFile.string()});
      if (!job.textFile.empty()) say.insert(say.end(), {"--text-file", job.textFile.string()});
      else
        say.insert(say.end(), {"--", job.text});  // text that starts with '-' stays text
      commands.push_back(say);
      break;
    }
    case JobKind::Export: {
      std::vector<std::string> exp{"export", headFolderOf(file, job, out).string(), "-o", (dir / "head.glb").string()};
      opt(exp, "texture_format", "--texture-format");
      opt(exp, "texture_size", "--texture-size");
      opt(exp, "light", "--light");
      if (s.value("head_only", false)) exp.emplace_back("--head-only");
      if (!job.fapFile.empty()) exp.insert(exp.end(), {"--fap", job.fapFile.string()});
      commands.push_back(exp);
      break;
    }
  }
  return commands;
}

}  // namespace

std::string utcNow(const char* format) {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, format, &tm);
  return buf;
}

fs::path metaDir(const fs::path& out) { return out / ".batch"; }
fs::path logPath(const fs::path& out, const std::string& name) { return metaDir(out) / "logs" / (name + ".log"); }
fs::path statusPath(const fs::path& out, const std::string& name) { return metaDir(out) / "status" / (name + ".json"); }

std::string taskHash(const BatchFile& file, size_t index, const TaskOptions& options) {
  return jobHash(file, index, "device=" + options.device);
}

bool isCurrent(const BatchFile& file, size_t index, const fs::path& out, const std::string& hash) {
  const Job& job = file.jobs[index];
  const json record = readJson(recordPath(out, job.name));
  if (!record.is_object() || record.value("hash", "") != hash) return false;
  std::error_code ec;
  for (const std::string& f : jobOutputs(job))
    if (!fs::is_regular_file(out / job.name / f, ec)) return false;
  return true;
}

json readStatus(const fs::path& out, const std::string& name) { return readJson(statusPath(out, name)); }

std::string lastError(const fs::path& log) {
  std::ifstream in(log, std::ios::binary);
  std::string line, last, lastTool;
  while (std::getline(in, line)) {
    if (const size_t cr = line.rfind('\r'); cr != std::string::npos) line = line.substr(cr + 1);  // progress bars
    if (line.empty()) continue;
    last = line;
    if (line.rfind("facestyler: ", 0) == 0 && line.rfind("facestyler: note:", 0) != 0) lastTool = line;
  }
  std::string why = lastTool.empty() ? last : lastTool.substr(12);
  if (why.size() > 300) why = why.substr(0, 297) + "...";
  return why;
}

int runTask(const BatchFile& file, size_t index, const fs::path& out, const TaskOptions& options) {
  const Job& job = file.jobs[index];
  const auto start = std::chrono::steady_clock::now();
  for (const char* sub : {"logs", "status", "locks"}) fs::create_directories(metaDir(out) / sub);
  fs::create_directories(out / job.name);
  json status = {{"name", job.name},
                 {"kind", toString(job.kind)},
                 {"line", job.line},
                 {"task", index},
                 {"run", options.run},
                 {"log", logPath(out, job.name).string()},
                 {"started", utcNow("%Y-%m-%dT%H:%M:%SZ")}};
  const auto finish = [&](const std::string& state, const std::string& error, long maxRssKb) {
    status["state"] = state;
    status["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    status["max_rss_kb"] = maxRssKb;
    if (!error.empty()) status["error"] = error;
    json outputs = json::array();
    if (state == "done" || state == "skipped")
      for (const std::string& f : jobOutputs(job)) outputs.push_back((out / job.name / f).string());
    status["outputs"] = outputs;
    writeFileAtomically(statusPath(out, job.name), status.dump(2) + "\n");
    return state == "failed" ? 1 : 0;
  };

  std::optional<FileLock> lock;
  try {
    lock.emplace(metaDir(out) / "locks" / (job.name + ".lock"), "job '" + job.name + "' is running in another batch");
  } catch (const Error& e) {
    return finish("failed", e.what(), 0);  // the other run's status stays its own
  }
  const std::string hash = taskHash(file, index, options);
  if (!options.force && isCurrent(file, index, out, hash)) return finish("skipped", "", 0);
  if (job.needs) {
    const size_t dep = *job.needs;
    if (!isCurrent(file, dep, out, taskHash(file, dep, options)))
      return finish("failed", "its head job '" + file.jobs[dep].name + "' has not completed", 0);
  }

  std::error_code ec;
  fs::remove(recordPath(out, job.name), ec);  // until the new outputs are all in
  status["state"] = "running";
  writeFileAtomically(statusPath(out, job.name), status.dump(2) + "\n");
  const fs::path log = logPath(out, job.name);
  { std::ofstream truncate(log, std::ios::trunc); }
  long maxRss = 0;
  for (std::vector<std::string> command : commandsFor(file, index, out)) {
    std::vector<std::string> args{selfPath().string()};
    if (!options.device.empty()) args.insert(args.end(), {"--device", options.device});
    if (options.validate) args.emplace_back("--validate");
    args.insert(args.end(), command.begin(), command.end());
    {
      std::ofstream note(log, std::ios::app);
      note << "batch: facestyler " << command[0] << "\n";
    }
    const std::optional<Exit> exit = waitChild(startChild(args, log));
    if (!exit) return finish("failed", "lost the child process running " + command[0], maxRss);
    maxRss = std::max(maxRss, exit->maxRssKb);
    if (exit->code != 0) {
      const std::string why = exit->signal ? command[0] + " " + exit->describe() : lastError(log);
      return finish("failed", why.empty() ? command[0] + " " + exit->describe() : why, maxRss);
    }
  }
  for (const std::string& f : jobOutputs(job))
    if (!fs::is_regular_file(out / job.name / f, ec))
      return finish("failed", "its commands succeeded but did not write " + f, maxRss);
  const json record = {{"hash", hash}, {"kind", toString(job.kind)}, {"outputs", jobOutputs(job)}};
  writeFileAtomically(recordPath(out, job.name), record.dump(2) + "\n");
  return finish("done", "", maxRss);
}

}  // namespace facestyler::batch
