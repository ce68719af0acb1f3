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
    throw Error(ErrorKind::InvalidInput, "--script: " + c.verb + ": '" + s + "' is not a number");
  return v;
}

size_t arity(const std::string& verb) {
  if (verb == "select" || verb == "saveas" || verb == "overlay" || verb == "view" || verb == "screenshot") return 1;
  if (verb == "drag") return 3;
  if (verb == "orbit") return 2;
  if (verb == "pause" || verb == "open" || verb == "tool" || verb == "mirror") return 1;
  return 0;
}

}  // namespace

std::vector<ScriptCommand> parseScript(const std::string& text) {
  std::vector<ScriptCommand> out;
  std::istringstream parts(text);
  for (std::string part; std::getline(parts, part, ';');) {
    std::istringstream words(part);
    ScriptCommand c;
    if (!(words >> c.verb)) continue;
    for (std::string w; words >> w;) c.args.push_back(w);
    static const char* const known[] = {"select", "drag",    "undo", "redo",       "save",  "saveas", "bake",
                                        "wait",   "overlay", "view", "orbit",      "speak", "pause",  "open",
                                        "tool",   "mirror",  "help", "screenshot", "quit"};
    if (std::find(std::begin(known), std::end(known), c.verb) == std::end(known))
      throw Error(ErrorKind::InvalidInput, "--script: unknown command '" + c.verb + "'");
    if (c.args.size() < arity(c.verb))
      throw Error(ErrorKind::InvalidInput,
                  "--script: '" + part + "' needs " + std::to_string(arity(c.verb)) + " argument(s)");
    out.push_back(std::move(c));
  }
  return out;
}

std::string ScriptRunner::step(EditorApp& app) {
  if (done()) return {};
  const ScriptCommand& c = commands_[next_];
  const auto finish = [&] { ++next_; };
  if (c.verb == "select") {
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
    finish();
  } else if (c.verb == "drag") {
    const int events = c.args.size() > 3 ? int(number(c, 3)) : 10;
    if (dragEvent_ == 0) app.beginDrag(app.viewIndex(c.args[0]));
    ++dragEvent_;
    const float f = float(dragEvent_) / float(std::max(events, 1));
    app.dragTo(glm::vec2(number(c, 1), number(c, 2)) * f);
    if (dragEvent_ >= events) {
      app.endDrag();
      dragEvent_ = 0;
      finish();
    }
  } else if (c.verb == "undo") {
    app.undo();
    finish();
  } else if (c.verb == "redo") {
    app.redo();
    finish();
  } else if (c.verb == "save") {
    app.save();  // as the menu: an error goes to the status bar and stderr
    finish();
  } else if (c.verb == "saveas") {
    app.saveAs(c.args[0]);
    finish();
  } else if (c.verb == "tool") {
    const std::string& t = c.args[0];
    if (t != "move" && t != "scale" && t != "rotate")
      throw Error(ErrorKind::InvalidInput, "--script: tool: '" + t + "' is not move, scale or rotate");
    app.setTool(t == "move" ? 0 : t == "scale" ? 1 : 2);
    finish();
  } else if (c.verb == "mirror") {
    app.setMirror(c.args[0] == "on");
    finish();
  } else if (c.verb == "help") {
    app.toggleHelp();
    finish();
  } else if (c.verb == "bake") {
    if (!bakeStarted_) {
      app.startFullBake();
      bakeStarted_ = true;
    } else if (!app.baking()) {
      if (!app.lastBakeError().empty()) throw Error(ErrorKind::InvalidInput, "--script: " + app.lastBakeError());
      bakeStarted_ = false;
      finish();
    }
  } else if (c.verb == "wait") {
    if (!app.baking() && !app.liveMapsPending()) finish();
  } else if (c.verb == "overlay") {
    // overlay ALPHA [textured|silhouette|weights]
    const std::string kind = c.args.size() > 1 ? c.args[1] : "textured";
    if (kind != "textured" && kind != "silhouette" && kind != "weights")
      throw Error(ErrorKind::InvalidInput, "--script: overlay: '" + kind + "' is not textured, silhouette or weights");
    app.showOverlay(number(c, 0), kind == "textured" ? 0 : kind == "silhouette" ? 1 : 2);
    finish();
  } else if (c.verb == "open") {
    if (app.document().dirty()) throw Error(ErrorKind::InvalidInput, "--script: open: unsaved changes (save first)");
    app.requestOpen(OpenRequest{c.args[0], {}, {}, {}});
    finish();
  } else if (c.verb == "pause") {
    const auto now = std::chrono::steady_clock::now();
    if (!pauseUntil_)
      pauseUntil_ = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(number(c, 0)));
    if (now >= *pauseUntil_) {
      pauseUntil_.reset();
      finish();
    }
  } else if (c.verb == "speak") {
    app.play(c.args.empty() ? std::string() : c.args[0]);
    finish();
  } else if (c.verb == "orbit") {
    app.orbit(number(c, 0), number(c, 1));
    finish();
  } else if (c.verb == "view") {
    app.activate(app.viewIndex(c.args[0]));
    finish();
  } else if (c.verb == "screenshot") {
    finish();
    return c.args[0];
  } else if (c.verb == "quit") {
    app.requestQuit();
    finish();
  }
  return {};
}

}  // namespace facestyler::editor
