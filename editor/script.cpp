#include "script.h"

#include "app.h"
#include "point_groups.h"

#include "core/error.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <sstream>

namespace facestyler::editor {
namespace {

float number(const ScriptCommand& c, size_t i) {
  const std::string& s = c.args.at(i);
  float v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size())
    throw Error(ErrorKind::InvalidInput, "--script: " + c.name + ": '" + s + "' is not a number");
  return v;
}

// One step of a command: done (the next command runs next frame), or not yet
// (it is run again); a screenshot path when this frame must be saved.
struct StepResult {
  bool done = true;
  std::string screenshot;
};
using Handler = StepResult (*)(ScriptProgress&, EditorApp&, const ScriptCommand&);

void selectCommand(EditorApp& app, const ScriptCommand& c) {
  std::vector<FdpId>& sel = app.selection();
  sel.clear();
  if (c.args[0] == "group") {
    std::string name;
    for (size_t i = 1; i < c.args.size(); ++i) name += (i > 1 ? " " : "") + c.args[i];
    const PointGroup* g = findGroup(name);
    if (!g) throw Error(ErrorKind::InvalidInput, "--script: no point group '" + name + "'");
    sel = g->points;
  } else {
    std::istringstream ids(c.args[0]);
    for (std::string id; std::getline(ids, id, ',');) {
      const auto parsed = parseFdpId(id);
      if (!parsed) throw Error(ErrorKind::InvalidInput, "--script: '" + id + "' is no feature point");
      sel.push_back(*parsed);
    }
  }
}

StepResult dragCommand(ScriptProgress& p, EditorApp& app, const ScriptCommand& c) {
  const int events = c.args.size() > 3 ? int(number(c, 3)) : 10;
  if (p.dragEvent == 0) app.beginDrag(app.viewIndex(c.args[0]));
  ++p.dragEvent;
  const float f = float(p.dragEvent) / float(std::max(events, 1));
  app.dragTo(glm::vec2(number(c, 1), number(c, 2)) * f);
  if (p.dragEvent < events) return {false, {}};
  app.endDrag();
  p.dragEvent = 0;
  return {};
}

void toolCommand(EditorApp& app, const ScriptCommand& c) {
  const std::string& t = c.args[0];
  for (const Tool candidate : {Tool::Move, Tool::Scale, Tool::Rotate})
    if (t == toolName(candidate)) {
      app.setTool(candidate);
      return;
    }
  throw Error(ErrorKind::InvalidInput, "--script: tool: '" + t + "' is not move, scale or rotate");
}

StepResult bakeCommand(ScriptProgress& p, EditorApp& app, const ScriptCommand&) {
  if (!p.bakeStarted) {
    app.startFullBake();
    p.bakeStarted = true;
    return {false, {}};
  }
  if (app.baking()) return {false, {}};
  if (!app.lastBakeError().empty()) throw Error(ErrorKind::InvalidInput, "--script: " + app.lastBakeError());
  p.bakeStarted = false;
  return {};
}

// overlay ALPHA [textured|silhouette|weights]
void overlayCommand(EditorApp& app, const ScriptCommand& c) {
  const std::string kind = c.args.size() > 1 ? c.args[1] : "textured";
  static const std::pair<const char*, Look> kinds[] = {
      {"textured", Look::Textured}, {"silhouette", Look::Silhouette}, {"weights", Look::Weights}};
  for (const auto& [name, look] : kinds)
    if (kind == name) {
      app.showOverlay(number(c, 0), look);
      return;
    }
  throw Error(ErrorKind::InvalidInput, "--script: overlay: '" + kind + "' is not textured, silhouette or weights");
}

StepResult pauseCommand(ScriptProgress& p, EditorApp&, const ScriptCommand& c) {
  const auto now = std::chrono::steady_clock::now();
  if (!p.pauseUntil)
    p.pauseUntil = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(number(c, 0)));
  if (now < *p.pauseUntil) return {false, {}};
  p.pauseUntil.reset();
  return {};
}

void openCommand(EditorApp& app, const ScriptCommand& c) {
  if (app.document().dirty()) throw Error(ErrorKind::InvalidInput, "--script: open: unsaved changes (save first)");
  app.requestOpen(OpenRequest{c.args[0], {}, {}, {}});
}

// A command done in one step.
using Action = void (*)(EditorApp&, const ScriptCommand&);

struct VerbInfo {
  const char* name;
  ScriptVerb verb;
  size_t arity;     // arguments at least
  Handler run;      // a command that may take several frames, or
  Action act = {};  // one done at once
};

const VerbInfo kVerbs[] = {
    {"select", ScriptVerb::Select, 1, nullptr, selectCommand},
    {"drag", ScriptVerb::Drag, 3, dragCommand},
    {"undo", ScriptVerb::Undo, 0, nullptr, [](EditorApp& a, const ScriptCommand&) { a.undo(); }},
    {"redo", ScriptVerb::Redo, 0, nullptr, [](EditorApp& a, const ScriptCommand&) { a.redo(); }},
    // as the menu: an error goes to the status bar and stderr
    {"save", ScriptVerb::Save, 0, nullptr, [](EditorApp& a, const ScriptCommand&) { a.save(); }},
    {"saveas", ScriptVerb::SaveAs, 1, nullptr, [](EditorApp& a, const ScriptCommand& c) { a.saveAs(c.args[0]); }},
    {"bake", ScriptVerb::Bake, 0, bakeCommand},
    {"wait", ScriptVerb::Wait, 0,
     [](ScriptProgress&, EditorApp& a, const ScriptCommand&) {
       return StepResult{!a.baking() && !a.liveMapsPending(), {}};
     }},
    {"overlay", ScriptVerb::Overlay, 1, nullptr, overlayCommand},
    {"view", ScriptVerb::View, 1, nullptr,
     [](EditorApp& a, const ScriptCommand& c) { a.activate(a.viewIndex(c.args[0])); }},
    {"orbit", ScriptVerb::Orbit, 2, nullptr,
     [](EditorApp& a, const ScriptCommand& c) { a.orbit(number(c, 0), number(c, 1)); }},
    {"speak", ScriptVerb::Speak, 0, nullptr,
     [](EditorApp& a, const ScriptCommand& c) { a.play(c.args.empty() ? std::string() : c.args[0]); }},
    {"pause", ScriptVerb::Pause, 1, pauseCommand},
    {"open", ScriptVerb::Open, 1, nullptr, openCommand},
    {"tool", ScriptVerb::Tool, 1, nullptr, toolCommand},
    {"mirror", ScriptVerb::Mirror, 1, nullptr,
     [](EditorApp& a, const ScriptCommand& c) { a.setMirror(c.args[0] == "on"); }},
    {"help", ScriptVerb::Help, 0, nullptr, [](EditorApp& a, const ScriptCommand&) { a.toggleHelp(); }},
    {"screenshot", ScriptVerb::Screenshot, 1,
     [](ScriptProgress&, EditorApp&, const ScriptCommand& c) {
       return StepResult{true, c.args[0]};
     }},
    {"quit", ScriptVerb::Quit, 0, nullptr, [](EditorApp& a, const ScriptCommand&) { a.requestQuit(); }},
};

const VerbInfo& verbInfo(ScriptVerb verb) {
  for (const VerbInfo& v : kVerbs)
    if (v.verb == verb) return v;
  throw Error(ErrorKind::InvalidInput, "--script: a command with no handler");
}

}  // namespace

std::vector<ScriptCommand> parseScript(const std::string& text) {
  std::vector<ScriptCommand> out;
  std::istringstream parts(text);
  for (std::string part; std::getline(parts, part, ';');) {
    std::istringstream words(part);
    ScriptCommand c;
    if (!(words >> c.name)) continue;
    for (std::string w; words >> w;) c.args.push_back(w);
    const VerbInfo* info = nullptr;
    for (const VerbInfo& v : kVerbs)
      if (c.name == v.name) info = &v;
    if (!info) throw Error(ErrorKind::InvalidInput, "--script: unknown command '" + c.name + "'");
    if (c.args.size() < info->arity)
      throw Error(ErrorKind::InvalidInput,
                  "--script: '" + part + "' needs " + std::to_string(info->arity) + " argument(s)");
    c.verb = info->verb;
    out.push_back(std::move(c));
  }
  return out;
}

std::string ScriptRunner::step(EditorApp& app) {
  if (done()) return {};
  const ScriptCommand& c = commands_[next_];
  const VerbInfo& verb = verbInfo(c.verb);
  if (verb.act) {
    verb.act(app, c);
    ++next_;
    return {};
  }
  StepResult r = verb.run(progress_, app, c);
  if (r.done) ++next_;
  return std::move(r.screenshot);
}

}  // namespace facestyler::editor
