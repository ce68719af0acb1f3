// facestyler batch: the jobs file (JSON lines), read and checked whole before
// any work starts. The format is documented in docs/batch.md.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace facestyler::batch {

enum class JobKind { Head, Say, Export };
const char* toString(JobKind kind);

// NOLINTNEXTLINE(bugprone-exception-escape): nlohmann::json's noexcept move calls helpers not marked noexcept
struct Job {
  std::string name;  // OUT/<name>/ holds its output
  JobKind kind = JobKind::Head;
  size_t line = 0;      // 1-based, in the jobs file
  nlohmann::json spec;  // the line's object as given (options included)

  // head: front, then the optional left and right photographs (absolute);
  // or none, with `from` naming the head job whose project it bakes again.
  std::vector<std::filesystem::path> photos;
  // The job this one needs (its index in BatchFile::jobs): a head job's
  // `from`, a say or export job's `head` when that names a job.
  std::optional<size_t> needs;
  // say, export: a baked head's folder, when `head` names no job.
  std::filesystem::path headFolder;
  // say: the text, given inline or read from a file when the job runs.
  std::string text;
  std::filesystem::path textFile;
  // say: a recording of the text to lip-sync to, instead of the synthetic voice.
  std::filesystem::path audioFile;
  // export: an optional FAP file exported as an animation.
  std::filesystem::path fapFile;

  size_t level = 0;  // 0 for jobs that need no other job; 1 + the level of the job it needs
};

struct BatchFile {
  std::filesystem::path path;  // the jobs file
  std::vector<Job> jobs;       // ordered by level, then by line: a job's index is its task number
};

// Reads and checks the whole file. Every problem on every line is collected
// and reported at once in one Error(InvalidInput), each as "FILE:LINE: what";
// nothing is returned while any line is invalid. Relative paths in the file
// are taken from the file's folder.
BatchFile readBatchFile(const std::filesystem::path& path);

// The files a job writes into OUT/<name>/ (for a head: the baked head's
// face.fdp stands for its whole output set).
std::vector<std::string> jobOutputs(const Job& job);

// The folder a say or export job reads its head from.
std::filesystem::path headFolderOf(const BatchFile& file, const Job& job, const std::filesystem::path& out);

}  // namespace facestyler::batch
