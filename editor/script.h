// A scripted session (--script), for the tests and the benchmark: the editor's
// own actions, run one step per frame in the real window, as a user's clicks
// and drags would run them. Commands, separated by ';':
//   select ID[,ID...] | select group NAME   (9.3,3.5 | group eyes)
//   drag VIEW DX DY [EVENTS]                the selection, DX DY photo pixels, over EVENTS mouse events
//   tool move|scale|rotate | mirror on|off | help (F1's overlay)
//   undo | redo | save | saveas PATH (errors as in the window) | bake (a full bake; waits for it)
//   wait                                    until no bake is pending and the new maps are shown
//   overlay ALPHA [textured|silhouette|weights] | view NAME | orbit YAW PITCH (degrees) | speak [FAP] | pause SECONDS
//   open PROJECT (with nothing unsaved) | screenshot PATH | quit
#pragma once

#include <glm/glm.hpp>

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace facestyler::editor {

class EditorApp;

enum class ScriptVerb : std::uint8_t {
  Select,
  Drag,
  Undo,
  Redo,
  Save,
  SaveAs,
  Bake,
  Wait,
  Overlay,
  View,
  Orbit,
  Speak,
  Pause,
  Open,
  Tool,
  Mirror,
  Help,
  Screenshot,
  Quit,
};

struct ScriptCommand {
  ScriptVerb verb{};
  std::string name;  // as written (messages)
  std::vector<std::string> args;
};

// What a running command has done so far (a drag's events, a bake started, a pause's end).
struct ScriptProgress {
  int dragEvent = 0;
  bool bakeStarted = false;
  std::optional<std::chrono::steady_clock::time_point> pauseUntil;
};

// Throws Error(InvalidInput) naming the command that is not understood.
std::vector<ScriptCommand> parseScript(const std::string& text);

class ScriptRunner {
public:
  explicit ScriptRunner(std::vector<ScriptCommand> commands) : commands_(std::move(commands)) {}
  // One frame's step. Returns a screenshot path when this frame must be saved.
  std::string step(EditorApp& app);
  bool done() const { return next_ >= commands_.size(); }
  // Nothing to do this frame but wait (the script is over, or waits for a bake):
  // the program idles as it would for a user who is not touching it.
  bool idle() const {
    return done() || commands_[next_].verb == ScriptVerb::Wait || commands_[next_].verb == ScriptVerb::Bake;
  }

private:
  std::vector<ScriptCommand> commands_;
  size_t next_ = 0;
  ScriptProgress progress_;  // of the running command
};

}  // namespace facestyler::editor
