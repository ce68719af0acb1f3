#include "batch/batch_jobs.h"

#include "core/error.h"
#include "core/input_file.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <numeric>
#include <regex>
#include <set>

namespace facestyler::batch {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr size_t kMaxLineBytes = 1u << 20;
constexpr size_t kMaxJobs = 100000;
constexpr size_t kMaxReported = 50;

// What a value may be; checked per key and kind.
enum class Type { String, Bool, Int, Number, Strings };

struct KeySpec {
  Type type;
  double lo = 0, hi = 0;             // the range of Int and Number values
  std::vector<std::string> choices;  // the allowed String values, if listed
};

const std::map<std::string, KeySpec>& keysOf(JobKind kind) {
  static const std::map<std::string, KeySpec> head = {
      {"photos", {Type::Strings}},          {"from", {Type::String}},       {"size", {Type::Int, 64, 4096}},
      {"hair_size", {Type::Int, 64, 4096}}, {"previews", {Type::Bool}},     {"face", {Type::Int, 1, 1000}},
      {"focal", {Type::Number, 1, 5000}},   {"orthographic", {Type::Bool}}, {"mask", {Type::Bool}},
  };
  static const std::map<std::string, KeySpec> say = {
      {"head", {Type::String}},    {"text", {Type::String}},         {"text_file", {Type::String}},
      {"voice", {Type::String}},   {"rate", {Type::Int, 80, 450}},   {"fps", {Type::Int, 1, 120}},
      {"emotion", {Type::String}}, {"width", {Type::Int, 16, 4096}}, {"height", {Type::Int, 16, 4096}},
      {"fap", {Type::Bool}},       {"audio", {Type::String}},        {"wav", {Type::Bool}},
  };
  static const std::map<std::string, KeySpec> exportKeys = {
      {"head", {Type::String}},
      {"texture_format", {Type::String, 0, 0, {"png", "jpeg"}}},
      {"texture_size", {Type::Int, 0, 16384}},
      {"light", {Type::String, 0, 0, {"photo", "studio", "flat"}}},
      {"head_only", {Type::Bool}},
      {"fap_file", {Type::String}},
  };
  switch (kind) {
    case JobKind::Head: return head;
    case JobKind::Say: return say;
    case JobKind::Export: return exportKeys;
  }
  return head;
}

const char* typeName(Type t) {
  switch (t) {
    case Type::String: return "a string";
    case Type::Bool: return "true or false";
    case Type::Int: return "an integer";
    case Type::Number: return "a number";
    case Type::Strings: return "an array of strings";
  }
  return "?";
}

// The value's problem, or "" when it fits.
std::string checkValue(const json& v, const KeySpec& k) {
  const auto range = [&](double x) -> std::string {
    if (x < k.lo || x > k.hi)
      return "must be in [" + std::to_string(int64_t(k.lo)) + ", " + std::to_string(int64_t(k.hi)) + "]";
    return "";
  };
  switch (k.type) {
    case Type::String:
      if (!v.is_string()) break;
      if (!k.choices.empty() &&
          std::find(k.choices.begin(), k.choices.end(), v.get<std::string>()) == k.choices.end()) {
        std::string all;
        for (const std::string& c : k.choices) all += (all.empty() ? "" : "|") + c;
        return "must be one of " + all;
      }
      return "";
    case Type::Bool:
      if (v.is_boolean()) return "";
      break;
    case Type::Int:
      if (v.is_number_integer()) return range(v.get<double>());
      break;
    case Type::Number:
      if (v.is_number()) return range(v.get<double>());
      break;
    case Type::Strings:
      if (v.is_array() && std::all_of(v.begin(), v.end(), [](const json& e) { return e.is_string(); })) return "";
      break;
  }
  return std::string("must be ") + typeName(k.type);
}

// "abc…" cut to about 80 characters, with the length, for quoting input back.
std::string quoteInput(const std::string& s) {
  if (s.size() <= 80) return "'" + s + "'";
  return "'" + s.substr(0, 77) + "...' (" + std::to_string(s.size()) + " bytes)";
}

fs::path fromFile(const fs::path& base, const std::string& p) {
  const fs::path path(p);
  return (path.is_absolute() ? path : base / path).lexically_normal();
}

// Problems with an input file, or "" when it can be opened.
std::string inputProblem(const fs::path& p) {
  try {
    checkInputFile(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

bool isBakedHead(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "face.fdp", ec);
}

}  // namespace

const char* toString(JobKind kind) {
  switch (kind) {
    case JobKind::Head: return "head";
    case JobKind::Say: return "say";
    case JobKind::Export: return "export";
  }
  return "?";
}

BatchFile readBatchFile(const fs::path& path) {
  checkInputFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throwFileError(ErrorKind::Io, path.string(), "cannot be opened");
  const fs::path base = fs::absolute(path).parent_path();
  const std::string where = path.string();

  std::vector<std::string> errors;
  const auto problem = [&](size_t line, const std::string& what) {
    errors.push_back(where + ":" + std::to_string(line) + ": " + what);
  };

  std::vector<Job> jobs;
  std::map<std::string, size_t> byName;
  std::vector<std::string> refs;  // each job's dependency by name ("" if none), resolved below
  std::string text;
  size_t lineNo = 0;
  while (true) {
    text.clear();
    // A line is read in bounded pieces: a 1 GB line costs no more than 1 MiB.
    bool tooLong = false, any = false;
    char c = 0;
    while (in.get(c)) {
      any = true;
      if (c == '\n') break;
      if (text.size() < kMaxLineBytes) text.push_back(c);
      else
        tooLong = true;
    }
    if (!any) break;
    ++lineNo;
    if (tooLong) {
      problem(lineNo, "line longer than 1 MiB");
      continue;
    }
    if (std::all_of(text.begin(), text.end(), [](char ch) { return ch == ' ' || ch == '\t' || ch == '\r'; })) continue;
    if (jobs.size() == kMaxJobs) {
      problem(lineNo, "more than " + std::to_string(kMaxJobs) + " jobs in one file");
      break;
    }
    json obj = json::parse(text, nullptr, false);
    if (obj.is_discarded()) {
      problem(lineNo, "not valid JSON");
      continue;
    }
    if (!obj.is_object()) {
      problem(lineNo,
              "a job is a JSON object, e.g. {\"name\": \"ada\", \"kind\": \"head\", \"photos\": [\"ada.jpg\"]}");
      continue;
    }
    Job job;
    job.line = lineNo;
    const size_t before = errors.size();
    if (!obj.contains("name") || !obj["name"].is_string()) {
      problem(lineNo, "\"name\" (a string) is missing");
    } else {
      job.name = obj["name"].get<std::string>();
      static const std::regex valid("[A-Za-z0-9][A-Za-z0-9._-]{0,99}");
      if (!std::regex_match(job.name, valid))
        problem(lineNo, "name " + quoteInput(job.name) +
                            " must be 1-100 letters, digits, '.', '_' or '-', starting with a letter or digit");
      else if (const auto it = byName.find(job.name); it != byName.end())
        problem(lineNo,
                "name '" + job.name + "' is also the name of the job on line " + std::to_string(jobs[it->second].line));
    }
    const std::string kind = obj.contains("kind") && obj["kind"].is_string() ? obj["kind"].get<std::string>() : "";
    if (kind == "head") job.kind = JobKind::Head;
    else if (kind == "say")
      job.kind = JobKind::Say;
    else if (kind == "export")
      job.kind = JobKind::Export;
    else {
      problem(lineNo, obj.contains("kind")
                          ? "unknown job kind " + quoteInput(obj["kind"].dump()) + " (head, say or export)"
                          : "\"kind\" is missing (head, say or export)");
      continue;
    }
    const auto& keys = keysOf(job.kind);
    for (const auto& [key, value] : obj.items()) {
      if (key == "name" || key == "kind") continue;
      const auto it = keys.find(key);
      if (it == keys.end()) {
        problem(lineNo, "unknown key " + quoteInput(key) + " for a " + kind + " job");
        continue;
      }
      if (std::string bad = checkValue(value, it->second); !bad.empty()) {
        std::string what = "\"";
        what += key;
        what += "\" ";
        what += bad;
        problem(lineNo, what);
      }
    }
    std::string ref;
    if (errors.size() == before) {
      switch (job.kind) {
        case JobKind::Head:
          if (obj.contains("photos") == obj.contains("from")) {
            problem(lineNo,
                    "a head job takes \"photos\" (front, then optional left and right) or \"from\" (a head job "
                    "whose project it bakes again), not both or neither");
          } else if (obj.contains("photos")) {
            if (obj["photos"].empty() || obj["photos"].size() > 3)
              problem(lineNo, "\"photos\" holds 1 to 3 photographs: front, then optional left and right");
            for (const json& p : obj["photos"]) {
              job.photos.push_back(fromFile(base, p.get<std::string>()));
              if (const std::string bad = inputProblem(job.photos.back()); !bad.empty()) problem(lineNo, bad);
            }
          } else {
            ref = obj["from"].get<std::string>();
            if (obj.contains("face") || obj.contains("focal") || obj.contains("orthographic") || obj.contains("mask"))
              problem(lineNo,
                      "\"face\", \"focal\", \"orthographic\" and \"mask\" set up a project from photos; a "
                      "\"from\" job bakes an existing one");
          }
          break;
        case JobKind::Say:
          if (obj.contains("text") == obj.contains("text_file"))
            problem(lineNo, "a say job takes \"text\" or \"text_file\", one of them");
          else if (obj.contains("text"))
            job.text = obj["text"].get<std::string>();
          else if (job.textFile = fromFile(base, obj["text_file"].get<std::string>());
                   !inputProblem(job.textFile).empty())
            problem(lineNo, inputProblem(job.textFile));
          if (obj.contains("audio")) {
            job.audioFile = fromFile(base, obj["audio"].get<std::string>());
            if (const std::string bad = inputProblem(job.audioFile); !bad.empty()) problem(lineNo, bad);
          }
          if ((obj.value("width", 640) % 2) != 0 || (obj.value("height", 480) % 2) != 0)
            problem(lineNo, "a video's \"width\" and \"height\" must be even");
          [[fallthrough]];
        case JobKind::Export:
          if (!obj.contains("head")) problem(lineNo, "\"head\" is missing: a head job's name or a baked head's folder");
          else
            ref = obj["head"].get<std::string>();
          if (obj.contains("fap_file")) {
            job.fapFile = fromFile(base, obj["fap_file"].get<std::string>());
            if (const std::string bad = inputProblem(job.fapFile); !bad.empty()) problem(lineNo, bad);
          }
          break;
      }
    }
    job.spec = std::move(obj);
    if (!job.name.empty() && !byName.count(job.name)) byName[job.name] = jobs.size();
    jobs.push_back(std::move(job));
    refs.push_back(ref);
  }
  if (in.bad()) throwFileError(ErrorKind::Io, where, "cannot be read");
  if (jobs.empty() && errors.empty()) throwFileError(ErrorKind::InvalidInput, where, "holds no jobs");

  // Dependencies: a name in this file, else (for "head") a baked head's folder.
  for (size_t i = 0; i < jobs.size(); ++i) {
    const std::string& ref = refs[i];
    if (ref.empty()) continue;
    Job& job = jobs[i];
    if (const auto it = byName.find(ref); it != byName.end()) {
      if (jobs[it->second].kind != JobKind::Head)
        problem(job.line, "'" + ref + "' is a " + toString(jobs[it->second].kind) + " job (line " +
                              std::to_string(jobs[it->second].line) + "), not a head job");
      else
        job.needs = it->second;
    } else if (job.kind != JobKind::Head && isBakedHead(fromFile(base, ref))) {
      job.headFolder = fromFile(base, ref);
    } else {
      problem(job.line,
              quoteInput(ref) + (job.kind == JobKind::Head
                                     ? " names no head job in this file"
                                     : " names no head job in this file and no baked head's folder (face.fdp)"));
    }
  }
  // Levels, and cycles (head jobs baked "from" each other).
  std::vector<int> state(jobs.size(), 0);  // 0 new, 1 on the path, 2 done
  for (size_t start = 0; start < jobs.size(); ++start) {
    std::vector<size_t> chain;
    size_t i = start;
    while (state[i] == 0 && jobs[i].needs) {
      state[i] = 1;
      chain.push_back(i);
      i = *jobs[i].needs;
    }
    if (state[i] == 1) {  // back on the path: a cycle
      std::string names;
      const auto from = std::find(chain.begin(), chain.end(), i);
      for (auto it = from; it != chain.end(); ++it) names += jobs[*it].name + " -> ";
      for (auto it = from; it != chain.end(); ++it)
        problem(jobs[*it].line, "job '" + jobs[*it].name + "' is in a cycle: " + names + jobs[i].name);
      for (size_t p : chain) state[p] = 2;
      continue;
    }
    state[i] = 2;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      jobs[*it].level = jobs[*jobs[*it].needs].level + 1;
      state[*it] = 2;
    }
  }

  if (!errors.empty()) {
    std::sort(errors.begin(), errors.end(), [&](const std::string& a, const std::string& b) {
      const auto lineOf = [&](const std::string& e) { return std::stoul(e.substr(where.size() + 1)); };
      return lineOf(a) < lineOf(b);
    });
    std::string message = std::to_string(errors.size()) + " problem" + (errors.size() == 1 ? "" : "s") + " in " +
                          where + "; no job was started:";
    for (size_t e = 0; e < errors.size() && e < kMaxReported; ++e) message += "\n  " + errors[e];
    if (errors.size() > kMaxReported)
      message += "\n  ... and " + std::to_string(errors.size() - kMaxReported) + " more";
    throw Error(ErrorKind::InvalidInput, message);
  }

  // Order by level, then by line; dependencies follow the new indices.
  std::vector<size_t> order(jobs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return jobs[a].level < jobs[b].level; });
  std::vector<size_t> newIndex(jobs.size());
  for (size_t k = 0; k < order.size(); ++k) newIndex[order[k]] = k;
  BatchFile file;
  file.path = fs::absolute(path);
  for (size_t k : order) {
    file.jobs.push_back(std::move(jobs[k]));
    if (file.jobs.back().needs) file.jobs.back().needs = newIndex[*file.jobs.back().needs];
  }
  return file;
}

std::vector<std::string> jobOutputs(const Job& job) {
  switch (job.kind) {
    case JobKind::Head: {
      std::vector<std::string> out{"face.fdp", "face.png", "hair.wrl", "iris.png", "eyeball.png"};
      if (!job.photos.empty()) out.emplace_back("project/project.fsp");  // a "from" job bakes another's project
      return out;
    }
    case JobKind::Say: {
      std::vector<std::string> out{"video.mp4"};
      if (job.spec.value("fap", false)) out.emplace_back("speech.fap");
      if (job.spec.value("wav", false)) out.emplace_back("speech.wav");
      return out;
    }
    case JobKind::Export: return {"head.glb"};
  }
  return {};
}

fs::path headFolderOf(const BatchFile& file, const Job& job, const fs::path& out) {
  if (job.needs) return out / file.jobs[*job.needs].name;
  return job.headFolder;
}

}  // namespace facestyler::batch
