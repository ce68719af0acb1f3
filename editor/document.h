// The editor's document: a project (.fsp) and its FDP file, every edit an
// undoable step, saved atomically. No window code: the panels call this, and
// the tests drive it directly.
#pragma once

#include "project/project.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace facestyler::editor {

// What an edit can change: the views (alignment, photographs, masks) and the points.
struct DocumentState {
  Project project;
  FdpFile fdp;
  bool operator==(const DocumentState& o) const;
};

// Snapshot undo: each step keeps the state before and after it (a few kB).
class History {
public:
  static constexpr size_t kDefaultLimit = 256;
  explicit History(size_t limit = kDefaultLimit) : limit_(limit) {}

  void push(std::string label, DocumentState before, DocumentState after);
  // The state to return to, or nullptr when there is nothing to undo / redo.
  const DocumentState* undo();
  const DocumentState* redo();
  bool canUndo() const { return next_ > 0; }
  bool canRedo() const { return next_ < steps_.size(); }
  const std::string& undoLabel() const;  // empty when none
  const std::string& redoLabel() const;
  size_t size() const { return steps_.size(); }
  uint64_t pushes() const { return pushes_; }  // steps recorded so far, dropped ones included
  // Applies `f` to every state kept (Save As rebases their paths).
  void rewrite(const std::function<void(DocumentState&)>& f);

private:
  struct Step {
    std::string label;
    DocumentState before, after;
  };
  size_t limit_;
  std::vector<Step> steps_;
  size_t next_ = 0;  // steps_[0, next_) are done
  uint64_t pushes_ = 0;
};

class Document {
public:
  // Reads `fsp` and the FDP file its first view names. Throws Error naming the file.
  static Document open(const std::filesystem::path& fsp);
  // A document from a state not yet on disk (init's result); saving needs a path.
  Document(std::filesystem::path fsp, DocumentState state);

  const Project& project() const { return state_.project; }
  const FdpFile& fdp() const { return state_.fdp; }
  const DocumentState& state() const { return state_; }
  const std::filesystem::path& path() const { return path_; }
  // The FDP file's path (the first view's, resolved against the project).
  std::filesystem::path fdpPath() const;
  // A path written in the project, resolved against the project file.
  std::filesystem::path resolve(const std::string& projectPath) const;

  // One undoable step: `change` edits a copy of the state; nothing is recorded
  // when it leaves the state as it was. A throw from `change` leaves the document unchanged.
  void edit(const std::string& label, const std::function<void(DocumentState&)>& change);

  // A continuous edit (a drag): begin() keeps the state at its start, each
  // update() edits that start state afresh (so the drag's total is applied,
  // never accumulated rounding), end() records one step for the whole drag.
  void beginGesture(const std::string& label);
  void updateGesture(const std::function<void(DocumentState&)>& change);
  void endGesture();
  void cancelGesture();
  bool inGesture() const { return gesture_.has_value(); }

  bool undo();
  bool redo();
  const History& history() const { return history_; }

  // Changed since it was opened or last saved.
  bool dirty() const { return !(state_ == saved_); }
  // Writes the project and its FDP file together (core/atomic_file.h's
  // FileBatch): either both are new or both are as they were.
  void save();
  // Saves to `fsp` (its FDP file beside it, <stem>.fdp); the paths the project
  // holds are rewritten relative to the new location. The document is then that file.
  void saveAs(const std::filesystem::path& fsp);

private:
  struct Gesture {
    std::string label;
    DocumentState start;
  };
  std::filesystem::path path_;
  DocumentState state_, saved_;
  History history_;
  std::optional<Gesture> gesture_;
};

// `projectPath` (written relative to `from`'s directory, or absolute) written
// relative to `to`'s directory (absolute when the two share no root).
std::string rebaseProjectPath(const std::string& projectPath, const std::filesystem::path& from,
                              const std::filesystem::path& to);

}  // namespace facestyler::editor
