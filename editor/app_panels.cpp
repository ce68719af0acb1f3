// The menu, the points panel (search, groups, hair by slice and strip, the
// selection), the status bar, the keyboard shortcuts and the Save As prompt.
#include "app.h"
#include "point_groups.h"

#include "core/error.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>

namespace facestyler::editor {
namespace {

constexpr float kMenuHeight = 20.0f, kStatusHeight = 24.0f, kPointsWidth = 300.0f;

bool contains(const std::vector<FdpId>& ids, FdpId id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); }

}  // namespace

void EditorApp::menuBar() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) {
      pathInput_ = doc_.path().string();
      openOpen_ = true;
    }
    if (ImGui::MenuItem("New from photographs...")) openNew_ = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Save", "Ctrl+S")) save();
    if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) {
      pathInput_ = doc_.path().string();
      openSaveAs_ = true;
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Bake", "Ctrl+B", false, !baking())) startFullBake();
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) closeRequested();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    const std::string undoText = "Undo " + doc_.history().undoLabel(), redoText = "Redo " + doc_.history().redoLabel();
    if (ImGui::MenuItem(undoText.c_str(), "Ctrl+Z", false, doc_.history().canUndo())) undo();
    if (ImGui::MenuItem(redoText.c_str(), "Ctrl+Y", false, doc_.history().canRedo())) redo();
    ImGui::Separator();
    ImGui::MenuItem("Mirror edits to the symmetric point", "M", &mirror_);
    if (ImGui::MenuItem("Select none", "Esc")) selection_.clear();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Show")) {
    ImGui::MenuItem("Face points", nullptr, &showFace_);
    ImGui::MenuItem("Hair points", nullptr, &showHair_);
    ImGui::MenuItem("Hair mesh outline", nullptr, &showHairMesh_);
    ImGui::MenuItem("Hide points outside the group", nullptr, &hideOthers_);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    ImGui::MenuItem("Keys and mouse", "F1", &showHelp_);
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void EditorApp::pointsPanel() {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0, kMenuHeight));
  ImGui::SetNextWindowSize(ImVec2(kPointsWidth, display.y - kMenuHeight - kStatusHeight));
  ImGui::Begin("Points", nullptr, kPanelFlags);

  ImGui::TextUnformatted("Tool");
  if (ImGui::RadioButton("Move (G)", tool_ == Tool::Move)) tool_ = Tool::Move;
  ImGui::SameLine();
  if (ImGui::RadioButton("Scale (S)", tool_ == Tool::Scale)) tool_ = Tool::Scale;
  ImGui::SameLine();
  if (ImGui::RadioButton("Rotate (R)", tool_ == Tool::Rotate)) tool_ = Tool::Rotate;
  ImGui::Checkbox("Mirror (M)", &mirror_);

  const auto& groups = pointGroups();
  const char* current = groupFilter_ < 0 ? "all points" : groups[size_t(groupFilter_)].name.c_str();
  if (ImGui::BeginCombo("group", current)) {
    if (ImGui::Selectable("all points", groupFilter_ < 0)) groupFilter_ = -1;
    for (size_t i = 0; i < groups.size(); ++i)
      if (ImGui::Selectable(groups[i].name.c_str(), groupFilter_ == int(i))) groupFilter_ = int(i);
    ImGui::EndCombo();
  }
  if (groupFilter_ >= 0 && ImGui::Button("Select the group")) selection_ = groups[size_t(groupFilter_)].points;
  ImGui::SameLine();
  ImGui::Checkbox("hide others", &hideOthers_);
  ImGui::InputTextWithHint("##search", "search: 9.3, nose, strip 7", &search_);

  std::vector<FdpId> listed = searchPoints(search_);
  if (groupFilter_ >= 0) {
    const auto& g = groups[size_t(groupFilter_)].points;
    std::erase_if(listed, [&](FdpId id) { return !contains(g, id); });
  }
  ImGui::BeginChild("list", ImVec2(0, -110), true);
  ImGuiListClipper clipper;
  clipper.Begin(int(listed.size()));
  while (clipper.Step())
    for (int row = clipper.DisplayStart; row < clipper.DisplayEnd; ++row) {
      const FdpId id = listed[size_t(row)];
      const std::string label = toString(id) + "  " + describe(id);
      if (ImGui::Selectable(label.c_str(), contains(selection_, id))) {
        if (ImGui::GetIO().KeyCtrl) {
          if (contains(selection_, id)) std::erase(selection_, id);
          else
            selection_.push_back(id);
        } else {
          selection_ = {id};
        }
      }
    }
  ImGui::EndChild();

  ImGui::Text("%zu selected", selection_.size());
  if (selection_.size() == 1) {
    const FdpId id = selection_.front();
    ImGui::TextWrapped("%s %s", toString(id).c_str(), describe(id).c_str());
    if (const auto& p = doc_.fdp().points[id]) {
      glm::vec3 v = *p;
      if (ImGui::InputFloat3("model", &v.x, "%.4f", ImGuiInputTextFlags_EnterReturnsTrue)) {
        doc_.edit("set " + toString(id), [&](DocumentState& s) { s.fdp.points[id] = v; });
        recalibrate();
        requestQuickBake();
      }
    }
  }
  ImGui::End();
}

void EditorApp::helpWindow() {
  if (!showHelp_) return;
  static constexpr const char* kKeys[][2] = {
      {"F1", "this help"},
      {"Ctrl+O", "open a project"},
      {"Ctrl+S / Ctrl+Shift+S", "save / save as"},
      {"Ctrl+Z / Ctrl+Y (Ctrl+Shift+Z)", "undo / redo"},
      {"Ctrl+B", "bake the head (as facestyler bake)"},
      {"Ctrl+Q", "quit (asks about unsaved changes)"},
      {"G / S / R", "move / scale / rotate tool"},
      {"M", "mirror edits to the symmetric point"},
      {"Esc", "select none"},
      {"click, Shift/Ctrl+click", "select a point, add to the selection"},
      {"drag on empty photo", "box selection"},
      {"drag a selected point", "move / scale / rotate the selection"},
      {"wheel, right or middle drag", "zoom, pan the photo"},
      {"Alt+drag, Alt+wheel", "move, scale the photo under the head (alignment)"},
      {"drag / wheel on the head", "orbit / zoom"},
  };
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::Begin("Keys and mouse (F1)", &showHelp_, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
  if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
    for (const auto& [key, what] : kKeys) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(key);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(what);
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

void EditorApp::statusBar() {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0, display.y - kStatusHeight));
  ImGui::SetNextWindowSize(ImVec2(display.x, kStatusHeight));
  ImGui::Begin("status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  ImGui::Text("%s%s  |  %zu undo step(s)  |  %s", doc_.path().filename().string().c_str(), doc_.dirty() ? " *" : "",
              doc_.history().size(), status_.c_str());
  ImGui::End();
}

void EditorApp::shortcuts() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  const auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  if (pressed(GLFW_KEY_F1)) showHelp_ = !showHelp_;
  if (io.KeyCtrl) {
    if (pressed(GLFW_KEY_Z) && !io.KeyShift) undo();
    if (pressed(GLFW_KEY_Y) || (pressed(GLFW_KEY_Z) && io.KeyShift)) redo();
    if (pressed(GLFW_KEY_S) && !io.KeyShift) save();
    if (pressed(GLFW_KEY_S) && io.KeyShift) {
      pathInput_ = doc_.path().string();
      openSaveAs_ = true;
    }
    if (pressed(GLFW_KEY_B) && !baking()) startFullBake();
    if (pressed(GLFW_KEY_Q)) closeRequested();
    if (pressed(GLFW_KEY_O)) {
      pathInput_ = doc_.path().string();
      openOpen_ = true;
    }
    return;
  }
  if (pressed(GLFW_KEY_G)) tool_ = Tool::Move;
  if (pressed(GLFW_KEY_S)) tool_ = Tool::Scale;
  if (pressed(GLFW_KEY_R)) tool_ = Tool::Rotate;
  if (pressed(GLFW_KEY_M)) mirror_ = !mirror_;
  if (pressed(GLFW_KEY_ESCAPE)) selection_.clear();
}

void EditorApp::closeRequested() {
  if (!doc_.dirty()) {
    quit_ = true;
    return;
  }
  quitAfterDiscard_ = true;
  openDiscard_ = true;
}

// Opening another project asks first about unsaved changes.
namespace {
void openOrAsk(bool dirty, OpenRequest r, std::optional<OpenRequest>& now, std::optional<OpenRequest>& later,
               bool& ask) {
  if (!dirty) {
    now = std::move(r);
    return;
  }
  later = std::move(r);
  ask = true;
}
}  // namespace

void EditorApp::popups() {
  if (std::exchange(openOpen_, false)) ImGui::OpenPopup("Open");
  if (std::exchange(openNew_, false)) ImGui::OpenPopup("New from photographs");
  if (std::exchange(openDiscard_, false)) ImGui::OpenPopup("Unsaved changes");
  if (ImGui::BeginPopupModal("Open", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("Project file (.fsp)");
    ImGui::SetNextItemWidth(480);
    const bool enter = ImGui::InputText("##open", &pathInput_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ImGui::Button("Open") || enter) {
      openOrAsk(doc_.dirty(), OpenRequest{pathInput_, {}, {}, {}}, openRequest_, afterDiscard_, openDiscard_);
      quitAfterDiscard_ = false;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  if (ImGui::BeginPopupModal("New from photographs", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("Feature points, pose, masks and hair are placed automatically (as facestyler init).");
    ImGui::SetNextItemWidth(420);
    ImGui::InputText("front photograph", &frontInput_);
    ImGui::SetNextItemWidth(420);
    ImGui::InputText("left (optional)", &leftInput_);
    ImGui::SetNextItemWidth(420);
    ImGui::InputText("right (optional)", &rightInput_);
    ImGui::SetNextItemWidth(420);
    ImGui::InputText("new project (.fsp)", &pathInput_);
    if (ImGui::Button("Create") && !frontInput_.empty() && !pathInput_.empty()) {
      openOrAsk(doc_.dirty(), OpenRequest{pathInput_, frontInput_, leftInput_, rightInput_}, openRequest_,
                afterDiscard_, openDiscard_);
      quitAfterDiscard_ = false;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s has unsaved changes.", doc_.path().filename().string().c_str());
    const auto proceed = [&] {
      if (quitAfterDiscard_) quit_ = true;
      else
        openRequest_ = std::exchange(afterDiscard_, std::nullopt);
      ImGui::CloseCurrentPopup();
    };
    if (ImGui::Button("Save")) {
      save();
      if (!doc_.dirty()) proceed();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard")) proceed();
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      afterDiscard_.reset();
      quitAfterDiscard_ = false;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  if (openSaveAs_) {
    ImGui::OpenPopup("Save As");
    openSaveAs_ = false;
  }
  if (ImGui::BeginPopupModal("Save As", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("Project file (.fsp); its FDP file is written beside it.");
    ImGui::SetNextItemWidth(480);
    const bool enter = ImGui::InputText("##path", &pathInput_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ImGui::Button("Save") || enter) {
      saveAs(pathInput_);
      if (!doc_.dirty() && doc_.path() == std::filesystem::absolute(pathInput_)) ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

}  // namespace facestyler::editor
