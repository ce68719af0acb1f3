#include "document.h"

#include "core/atomic_file.h"
#include "core/error.h"

#include <utility>

namespace facestyler::editor {

bool DocumentState::operator==(const DocumentState& o) const {
  return project == o.project && fdp.points.face == o.fdp.points.face && fdp.points.hair == o.fdp.points.hair &&
         fdp.faceUv == o.fdp.faceUv && fdp.hairUv == o.fdp.hairUv;
}

void History::push(std::string label, DocumentState before, DocumentState after) {
  steps_.resize(next_);  // a new edit drops what was undone
  steps_.push_back({std::move(label), std::move(before), std::move(after)});
  if (steps_.size() > limit_) steps_.erase(steps_.begin(), steps_.begin() + ptrdiff_t(steps_.size() - limit_));
  next_ = steps_.size();
  ++pushes_;
}

const DocumentState* History::undo() {
  if (!canUndo()) return nullptr;
  return &steps_[--next_].before;
}

const DocumentState* History::redo() {
  if (!canRedo()) return nullptr;
  return &steps_[next_++].after;
}

void History::rewrite(const std::function<void(DocumentState&)>& f) {
  for (Step& s : steps_) {
    f(s.before);
    f(s.after);
  }
}

const std::string& History::undoLabel() const {
  static const std::string none;
  return canUndo() ? steps_[next_ - 1].label : none;
}

const std::string& History::redoLabel() const {
  static const std::string none;
  return canRedo() ? steps_[next_].label : none;
}

Document Document::open(const std::filesystem::path& fsp) {
  DocumentState state;
  state.project = readFsp(fsp);
  if (state.project.views.empty()) throw Error(ErrorKind::Format, fsp.string() + ": the project has no view");
  state.fdp = readFdpFile(
      requireProjectFile(fsp, state.project.views.front().fdp, "fdp", state.project.views.front().lines.fdp));
  Document d(fsp, std::move(state));
  return d;
}

Document::Document(std::filesystem::path fsp, DocumentState state)
    : path_(std::move(fsp)), state_(std::move(state)), saved_(state_) {}

std::filesystem::path Document::fdpPath() const {
  if (state_.project.views.empty()) return path_.parent_path() / (path_.stem().string() + ".fdp");
  return resolve(state_.project.views.front().fdp);
}

std::filesystem::path Document::resolve(const std::string& projectPath) const {
  return resolveProjectPath(path_, projectPath);
}

void Document::edit(const std::string& label, const std::function<void(DocumentState&)>& change) {
  if (gesture_) endGesture();
  DocumentState next = state_;
  change(next);
  if (next == state_) return;
  history_.push(label, state_, next);
  state_ = std::move(next);
}

void Document::beginGesture(const std::string& label) {
  if (gesture_) endGesture();
  gesture_ = Gesture{label, state_};
}

void Document::updateGesture(const std::function<void(DocumentState&)>& change) {
  if (!gesture_) return;
  DocumentState next = gesture_->start;
  change(next);
  state_ = std::move(next);
}

void Document::endGesture() {
  if (!gesture_) return;
  Gesture g = std::move(*gesture_);
  gesture_.reset();
  if (!(g.start == state_)) history_.push(std::move(g.label), std::move(g.start), state_);
}

void Document::cancelGesture() {
  if (!gesture_) return;
  state_ = std::move(gesture_->start);
  gesture_.reset();
}

bool Document::undo() {
  if (gesture_) endGesture();
  const DocumentState* s = history_.undo();
  if (!s) return false;
  state_ = *s;
  return true;
}

bool Document::redo() {
  if (gesture_) cancelGesture();
  const DocumentState* s = history_.redo();
  if (!s) return false;
  state_ = *s;
  return true;
}

void Document::save() {
  if (gesture_) endGesture();
  if (state_.project.views.empty()) throw Error(ErrorKind::InvalidInput, path_.string() + ": a project needs a view");
  const std::filesystem::path fdp = fdpPath();
  FileBatch batch;
  batch.write(fdp, [&](const std::filesystem::path& tmp) { writeFdpFile(tmp, state_.fdp); });
  batch.write(path_, [&](const std::filesystem::path& tmp) { writeFsp(tmp, state_.project); });
  // The batch renames the FDP file first; should the project's rename then
  // fail, the old FDP file comes back from a second link to it, so the pair
  // on disk is the old one or the new one, never half of each.
  std::error_code ec;
  std::optional<std::filesystem::path> backup;
  if (std::filesystem::exists(fdp, ec)) {
    backup = temporaryPathFor(fdp);
    std::filesystem::create_hard_link(fdp, *backup, ec);
    if (ec) backup.reset();  // a file system without hard links: the batch alone
  }
  try {
    batch.commit();
  } catch (...) {
    if (backup) std::filesystem::rename(*backup, fdp, ec);
    throw;
  }
  if (backup) std::filesystem::remove(*backup, ec);
  saved_ = state_;
}

void Document::saveAs(const std::filesystem::path& fsp) {
  if (gesture_) endGesture();
  const std::filesystem::path target = std::filesystem::absolute(fsp);
  const std::string fdpName = target.stem().string() + ".fdp";
  const std::filesystem::path from = path_;
  const auto rebase = [&](DocumentState& s) {
    for (View& v : s.project.views) {
      v.fdp = fdpName;
      if (v.image) v.image = rebaseProjectPath(*v.image, from, target);
      if (v.mask) v.mask = rebaseProjectPath(*v.mask, from, target);
    }
  };
  DocumentState moved = state_;
  rebase(moved);
  const DocumentState oldState = std::exchange(state_, std::move(moved));
  path_ = target;
  try {
    save();
  } catch (...) {
    path_ = from;
    state_ = oldState;
    throw;
  }
  history_.rewrite(rebase);  // undo after Save As keeps the photographs found
}

std::string rebaseProjectPath(const std::string& projectPath, const std::filesystem::path& from,
                              const std::filesystem::path& to) {
  const std::filesystem::path absolute = std::filesystem::absolute(resolveProjectPath(from, projectPath));
  const std::filesystem::path toDir = std::filesystem::absolute(to).parent_path();
  std::filesystem::path rel = absolute.lexically_normal().lexically_relative(toDir.lexically_normal());
  if (rel.empty()) return absolute.lexically_normal().string();
  return rel.generic_string();
}

}  // namespace facestyler::editor
