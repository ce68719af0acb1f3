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

StepResult select(ScriptProgress&, EditorApp& app, const ScriptCommand& c) {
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
  return {};
}

StepResult drag(ScriptProgress& p, EditorApp& app, const ScriptCommand& c) {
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

StepResult tool(ScriptProgress&, EditorApp& app, const ScriptCommand& c) {
  const std::string& t = c.args[0];
  for (const Tool candidate : {Tool::Move, Tool::Scale, Tool::Rotate})
    if (t == toolName(candidate)) {
      app.setTool(candidate);
      return {};
    }
  throw Error(ErrorKind::InvalidInput, "--script: tool: '" + t + "' is not move, scale or rotate");
}

StepResult bake(ScriptProgress& p, EditorApp& app, const ScriptCommand&) {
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
StepResult overlay(ScriptProgress&, EditorApp& app, const ScriptCommand& c) {
  const std::string kind = c.args.size() > 1 ? c.args[1] : "textured";
  static const std::pair<const char*, Look> kinds[] = {
      {"textured", Look::Textured}, {"silhouette", Look::Silhouette}, {"weights", Look::Weights}};
  for (const auto& [name, look] : kinds)
    if (kind == name) {
      app.showOverlay(number(c, 0), look);
      return {};
    }
  throw Error(ErrorKind::InvalidInput, "--script: overlay: '" + kind + "' is not textured, silhouette or weights");
}

StepResult pause(ScriptProgress& p, EditorApp&, const ScriptCommand& c) {
  const auto now = std::chrono::steady_clock::now();
  if (!p.pauseUntil)
    p.pauseUntil = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(number(c, 0)));
  if (now < *p.pauseUntil) return {false, {}};
  p.pauseUntil.reset();
  return {};
}

StepResult open(ScriptProgress&, EditorApp& app, const ScriptCommand& c) {
  if (app.document().dirty()) throw Error(ErrorKind::InvalidInput, "--script: open: unsaved changes (save first)");
  app.requestOpen(OpenRequest{c.args[0], {}, {}, {}});
  return {};
}

struct VerbInfo {
  const char* name;
  ScriptVerb verb;
  size_t arity;  // arguments at least
  Handler run;
};

const VerbInfo kVerbs[] = {
    {"select", ScriptVerb::Select, 1, select},
    {"drag", ScriptVerb::Drag, 3, drag},
    {"undo", ScriptVerb::Undo, 0,
     [](ScriptProgress&, EditorApp& app, const ScriptCommand&) {
       app.undo();
       return StepResult{};
     }},
    {"redo", ScriptVerb::Redo, 0,
     [](ScriptProgress&, EditorApp& app, const ScriptCommand&) {
       app.redo();
       return StepResult{};
     }},
    {"save", ScriptVerb::Save, 0,
     [](ScriptProgress&, EditorApp& app, const ScriptCommand&) {
       app.save();  // as the menu: an error goes to the status bar and stderr
       return StepResult{};
     }},
    {"saveas", ScriptVerb::SaveAs, 1,
     [](ScriptProgress&, EditorApp& app, const ScriptCommand& c) {
       app.saveAs(c.args[0]);
       return StepResult{};
     }},
    {"bake", ScriptVerb::Bake, 0, bake},
    {"wait", ScriptVerb::Wait, 0,
     [](ScriptProgress&, EditorApp& app, const ScriptCommand&) {
       return StepResult{!app.baking() && !app.liveMapsPending(), {}};
     }},
    {"overlay", ScriptVerb::Overlay, 1, overlay},
    {"view", ScriptVerb::View, 1,
     [](ScriptProgress&, EditorApp& app, const ScriptCommand& c) {
       app.activate(app.viewIndex(c.args[0]));
       return StepResult{};
     }},
    {"orbit", ScriptVerb::Orbit, 2,
     [](ScriptProgress&, EditorApp& app, const ScriptCommand& c) {
       app.orbit(number(c, 0), number(c, 1));
       return StepResult{};
     }},
    {"speak", ScriptVerb::Speak, 0,
     [](ScriptProgress&, EditorApp& app, const ScriptCommand& c) {
       app.play(c.args.empty() ? std::string() : c.args[0]);
       return StepResult{};
     }},
    {"pause", ScriptVerb::Pause, 1, pause},
    {"open", ScriptVerb::Open, 1, open},
    {"tool", ScriptVerb::Tool, 1, tool},
    {"mirror", ScriptVerb::Mirror, 1,
     [](ScriptProgress&, EditorApp& app, const ScriptCommand& c) {
       app.setMirror(c.args[0] == "on");
       return StepResult{};
     }},
    {"help", ScriptVerb::Help, 0,
     [](ScriptProgress&, EditorApp& app, const ScriptCommand&) {
       app.toggleHelp();
       return StepResult{};
     }},
    {"screenshot", ScriptVerb::Screenshot, 1,
     [](ScriptProgress&, EditorApp&, const ScriptCommand& c) {
       return StepResult{true, c.args[0]};
     }},
    {"quit", ScriptVerb::Quit, 0,
     [](ScriptProgress&, EditorApp& app, const ScriptCommand&) {
       app.requestQuit();
       return StepResult{};
     }},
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
  StepResult r = verbInfo(c.verb).run(progress_, app, c);
  if (r.done) ++next_;
  return std::move(r.screenshot);
}

}  // namespace facestyler::editor
