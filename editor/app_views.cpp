// The views: one tab per view with its photograph (pan, zoom), the points
// over it, the hair mesh's outline, the head overlay; clicking, box
// selection and dragging; the alignment's numeric fields and handles (Alt);
// adding, renaming, re-photographing and removing views.
#include "app.h"
#include "point_groups.h"

#include "core/error.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>

namespace facestyler::editor {
namespace {

constexpr float kMenuHeight = 20.0f, kStatusHeight = 24.0f, kPointsWidth = 300.0f, kHeadWidth = 380.0f;
}  // namespace

void EditorApp::viewsPanel() {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(kPointsWidth, kMenuHeight));
  ImGui::SetNextWindowSize(
      ImVec2(std::max(200.0f, display.x - kPointsWidth - kHeadWidth), display.y - kMenuHeight - kStatusHeight));
  ImGui::Begin("Views", nullptr, kPanelFlags);
  if (ImGui::BeginTabBar("views")) {
    for (size_t i = 0; i < doc_.project().views.size(); ++i) {
      const std::string label = doc_.project().views[i].name + "###view" + std::to_string(i);
      const ImGuiTabItemFlags flags = selectTab_ == i ? ImGuiTabItemFlags_SetSelected : 0;
      if (ImGui::BeginTabItem(label.c_str(), nullptr, flags)) {
        activeView_ = i;
        viewAlignment(i);
        viewCanvas(i);
        ImGui::EndTabItem();
      }
    }
    if (ImGui::TabItemButton("+", ImGuiTabItemFlags_Trailing)) {
      doc_.edit("add a view", [](DocumentState& s) {
        View v = s.project.views[frontViewIndex(s.project.views)];
        v.name = "view " + std::to_string(s.project.views.size() + 1);
        v.role = ViewRole::Extra;
        v.image.reset();
        v.mask.reset();
        s.project.views.push_back(v);
      });
      syncPhotos();
    }
    ImGui::EndTabBar();
    selectTab_.reset();
  }
  ImGui::End();
}

void EditorApp::viewAlignment(size_t i) {
  if (!ImGui::CollapsingHeader("View: alignment, photograph, overlay")) return;
  const View& view = doc_.project().views[i];
  // Each field: one undo step per drag of the field (a gesture while it is held).
  const auto field = [&](const char* name, bool changed, const std::function<void(View&)>& set) {
    if (ImGui::IsItemActivated()) doc_.beginGesture(std::string("align ") + view.name + ": " + name);
    if (changed) {
      if (!doc_.inGesture()) doc_.beginGesture(std::string("align ") + view.name + ": " + name);
      doc_.updateGesture([&](DocumentState& s) { set(s.project.views[i]); });
    }
    if (ImGui::IsItemDeactivated() && doc_.inGesture()) {
      const uint64_t before = doc_.history().pushes();
      doc_.endGesture();
      if (doc_.history().pushes() != before) requestQuickBake();  // the bake's views changed
    }
  };
  glm::vec2 t = view.imageTranslate, sc = view.imageScale;
  float r = view.imageRotate;
  glm::vec3 cam = view.cameraPos;
  field("translate", ImGui::DragFloat2("T (imageTranslate)", &t.x, 0.0005f, -10, 10, "%.4f"),
        [&](View& v) { v.imageTranslate = t; });
  field("scale", ImGui::DragFloat2("S (imageScale)", &sc.x, 0.0005f, 1e-4f, 100, "%.4f"),
        [&](View& v) { v.imageScale = glm::max(sc, glm::vec2(1e-4f)); });
  field("rotate", ImGui::DragFloat("R (imageRotate)", &r, 0.05f, -180, 180, "%.2f deg"),
        [&](View& v) { v.imageRotate = r; });
  field("camera", ImGui::DragFloat3("cameraPos", &cam.x, 0.005f, -10, 10, "%.3f"), [&](View& v) {
    if (glm::length(cam) > 1e-4f) v.cameraPos = cam;
  });
  bool perspective = view.focalLength.has_value();
  float focal = view.focalLength.value_or(1.5f);
  if (ImGui::Checkbox("perspective", &perspective))
    doc_.edit("camera of " + view.name, [&](DocumentState& s) {
      s.project.views[i].focalLength = perspective ? std::optional<float>(focal) : std::nullopt;
    });
  if (perspective) {
    ImGui::SameLine();
    field("focal length", ImGui::DragFloat("focal (image heights)", &focal, 0.01f, 0.2f, 20.0f, "%.3f"),
          [&](View& v) { v.focalLength = std::max(focal, 0.05f); });
  }
  ImGui::TextDisabled("handles: Alt+drag moves the photo under the head, Alt+wheel scales it");

  std::string name = view.name;
  if (ImGui::InputText("name", &name, ImGuiInputTextFlags_EnterReturnsTrue) && !name.empty())
    doc_.edit("rename " + view.name, [&](DocumentState& s) { s.project.views[i].name = name; });
  // The role (project/project.h): recorded once chosen; the front is the one the bake means.
  const auto current = static_cast<int>(viewRole(doc_.project().views, i));
  int role = current;
  if (ImGui::Combo("role", &role, "front\0left\0right\0extra\0") && role != current) {
    doc_.edit("role of " + view.name, [&](DocumentState& s) {
      const auto chosen = static_cast<ViewRole>(role);
      if (chosen == ViewRole::Front)  // one front: the old one becomes an extra view
        for (size_t k = 0; k < s.project.views.size(); ++k)
          if (k != i && viewRole(s.project.views, k) == ViewRole::Front) s.project.views[k].role = ViewRole::Extra;
      s.project.views[i].role = chosen;
    });
    requestQuickBake();  // the bake's front may have changed
  }
  std::string photo = view.image.value_or("");
  if (ImGui::InputText("photograph", &photo, ImGuiInputTextFlags_EnterReturnsTrue)) {
    doc_.edit("photograph of " + view.name, [&](DocumentState& s) {
      View& v = s.project.views[i];
      v.image = photo.empty() ? std::nullopt : std::optional<std::string>(photo);
      v.mask.reset();  // the old photograph's mask does not fit the new one
    });
    syncPhotos();
    requestQuickBake();
  }
  if (doc_.project().views.size() > 1 && ImGui::Button("Remove this view")) {
    doc_.edit("remove " + view.name,
              [&](DocumentState& s) { s.project.views.erase(s.project.views.begin() + ptrdiff_t(i)); });
    overlays_.clear();
    syncPhotos();
    requestQuickBake();
    return;
  }
  ImGui::SliderFloat("head overlay", &overlayBlend_, 0.0f, 1.0f, "%.2f");
  ImGui::SameLine();
  if (ImGui::RadioButton("textured", overlayKind_ == Look::Textured)) overlayKind_ = Look::Textured;
  ImGui::SameLine();
  if (ImGui::RadioButton("silhouette", overlayKind_ == Look::Silhouette)) overlayKind_ = Look::Silhouette;
  ImGui::SameLine();
  if (ImGui::RadioButton("weights", overlayKind_ == Look::Weights)) overlayKind_ = Look::Weights;
}

// One view's canvas (view_canvas.h), with what it shows this frame.
void EditorApp::viewCanvas(size_t i) {
  if (i >= photos_.size() || i >= canvases_.size()) return;
  CanvasLook look;
  look.photo = photos_[i].texture;
  look.photoSize = photos_[i].size;
  if (const auto it = overlays_.find(i); it != overlays_.end()) look.overlay = it->second.texture;
  look.overlayBlend = overlayBlend_;
  look.hairOutline = showHairMesh_ && showHair_;
  look.group = groupFilter_ >= 0 ? &pointGroups()[size_t(groupFilter_)].points : nullptr;
  canvases_[i].show(i, *this, look);
}

}  // namespace facestyler::editor
