// The views: one tab per view with its photograph (pan, zoom), the points
// over it, the hair mesh's outline, the head overlay; clicking, box
// selection and dragging; the alignment's numeric fields and handles (Alt);
// adding, renaming, re-photographing and removing views.
#include "app.h"
#include "point_groups.h"

#include "core/error.h"
#include "hair/hair_mesh.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>

namespace facestyler::editor {
namespace {

constexpr float kMenuHeight = 20.0f, kStatusHeight = 24.0f, kPointsWidth = 300.0f, kHeadWidth = 380.0f;
constexpr float kPickRadius = 7.0f;  // screen pixels

ImVec2 im(glm::vec2 v) { return {v.x, v.y}; }
glm::vec2 gl(ImVec2 v) { return {v.x, v.y}; }

// The change of the image translation that moves the photo's points by `pixels` (numerically: any rotation, any camera).
glm::vec2 translateForPixels(const View& view, glm::vec2 size, glm::vec2 pixels, const glm::vec3& probe) {
  const auto pixelAt = [&](glm::vec2 t) {
    View v = view;
    v.imageTranslate = t;
    return makeViewCamera(v, int(size.x), int(size.y)).pixelOf(probe);
  };
  const float h = 1e-3f * std::max(view.imageScale.y, 1e-6f);
  const glm::vec2 p0 = pixelAt(view.imageTranslate);
  const glm::vec2 dx = (pixelAt(view.imageTranslate + glm::vec2(h, 0)) - p0) / h;
  const glm::vec2 dy = (pixelAt(view.imageTranslate + glm::vec2(0, h)) - p0) / h;
  const glm::mat2 j(dx, dy);
  if (std::abs(glm::determinant(j)) < 1e-12f) return glm::vec2(0.0f);
  return glm::inverse(j) * pixels;
}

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

// The canvas's mapping between the photograph's pixels and the screen: its
// origin and size this frame, and the view's pan and zoom (live: the input may change them).
struct EditorApp::CanvasSpace {
  glm::vec2 origin, avail;
  ViewUi& ui;
  glm::vec2 toScreen(glm::vec2 px) const { return origin + ui.pan + px * ui.zoom; }
  glm::vec2 toPixel(glm::vec2 screen) const { return (screen - origin - ui.pan) / ui.zoom; }
};

// One view's photograph with its points: the layout, then the input, then the drawing.
void EditorApp::viewCanvas(size_t i) {
  if (i >= photos_.size()) return;
  const Photo& photo = photos_[i];
  ViewUi& ui = viewUi_[i];
  const CanvasSpace space{gl(ImGui::GetCursorScreenPos()),
                          glm::max(gl(ImGui::GetContentRegionAvail()), glm::vec2(64.0f)), ui};
  if (ui.zoom <= 0.0f) {  // fit
    ui.zoom = std::min(space.avail.x / photo.size.x, space.avail.y / photo.size.y);
    ui.pan = (space.avail - photo.size * ui.zoom) * 0.5f;
  }
  ImGui::InvisibleButton(
      "canvas", im(space.avail),
      ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
  std::vector<FdpId> candidates;
  for (FdpId id : allPoints())
    if (visible(id)) candidates.push_back(id);
  canvasInput(i, space, candidates);
  drawCanvas(i, space, candidates);
}

// Pan and zoom; Alt: the alignment's handles; click, box and drag the points.
void EditorApp::canvasInput(size_t i, const CanvasSpace& space, const std::vector<FdpId>& candidates) {
  const Photo& photo = photos_[i];
  ViewUi& ui = space.ui;
  const bool hovered = ImGui::IsItemHovered();
  ImGuiIO& io = ImGui::GetIO();
  const glm::vec2 mouse = gl(io.MousePos);
  const ViewCamera cam = cameraOf(i);
  if (hovered && io.MouseWheel != 0.0f) {
    if (io.KeyAlt) {
      const float f = std::pow(1.02f, -io.MouseWheel);
      doc_.edit("scale photo of " + doc_.project().views[i].name,
                [&](DocumentState& s) { s.project.views[i].imageScale *= f; });
      requestQuickBake();
    } else {
      const glm::vec2 at = space.toPixel(mouse);
      ui.zoom = std::clamp(ui.zoom * std::pow(1.15f, io.MouseWheel), 0.02f, 64.0f);
      ui.pan = mouse - space.origin - at * ui.zoom;
    }
  }
  if (ImGui::IsItemActive() &&
      (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle)))
    ui.pan += gl(io.MouseDelta);

  if (ImGui::IsItemClicked(ImGuiMouseButton_Left)) {
    dragStartMouse_ = mouse;
    if (io.KeyAlt) {
      doc_.beginGesture("move photo of " + doc_.project().views[i].name);
      dragView_.reset();
    } else if (const auto hit = pick(doc_.fdp().points, candidates, cam, space.toPixel(mouse), kPickRadius / ui.zoom)) {
      const bool selected = std::find(selection_.begin(), selection_.end(), *hit) != selection_.end();
      if (io.KeyShift || io.KeyCtrl) {
        if (!selected) selection_.push_back(*hit);
      } else if (!selected) {
        selection_ = {*hit};
      }
      beginDrag(i);
    } else {
      boxStart_ = mouse;
    }
  }
  if (ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    const glm::vec2 total = (mouse - dragStartMouse_) / ui.zoom;
    if (dragView_ == i) {
      if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) dragTo(total);
    } else if (doc_.inGesture() && !boxStart_) {
      const glm::vec3 probe = doc_.fdp().points[FdpId{9, 3}].value_or(glm::vec3(0.0f));
      doc_.updateGesture([&](DocumentState& s) {
        View& v = s.project.views[i];  // the gesture's start: the total drag applies to it
        v.imageTranslate += translateForPixels(v, photo.size, total, probe);
      });
    }
  }
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    if (dragView_ == i) endDrag();
    if (boxStart_) {
      std::vector<FdpId> boxed =
          pickBox(doc_.fdp().points, candidates, cam, space.toPixel(*boxStart_), space.toPixel(mouse));
      if (!io.KeyShift && !io.KeyCtrl) selection_.clear();
      for (FdpId id : boxed)
        if (std::find(selection_.begin(), selection_.end(), id) == selection_.end()) selection_.push_back(id);
      boxStart_.reset();
    } else if (doc_.inGesture() && !dragView_) {
      doc_.endGesture();
      requestQuickBake();
    }
  }
}

// The thesis's 180 hair triangles over the 101 hair points: one topology, whatever the points.
const std::vector<uint32_t>& hairTriangles() {
  static const std::vector<uint32_t> indices = buildHairMesh({}).indices;
  return indices;
}

// The photograph, the head overlay, the hair outline, the points, the box, the tooltip.
void EditorApp::drawCanvas(size_t i, const CanvasSpace& space, const std::vector<FdpId>& candidates) {
  const Photo& photo = photos_[i];
  const glm::vec2 mouse = gl(ImGui::GetIO().MousePos);
  const ViewCamera cam = cameraOf(i);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->PushClipRect(im(space.origin), im(space.origin + space.avail), true);
  if (photo.texture) draw->AddImage(photo.texture, im(space.toScreen({0, 0})), im(space.toScreen(photo.size)));
  else
    draw->AddRect(im(space.toScreen({0, 0})), im(space.toScreen(photo.size)), IM_COL32(120, 120, 120, 255));
  if (overlayBlend_ > 0.0f) {
    if (const auto it = overlays_.find(i); it != overlays_.end() && it->second.texture)
      draw->AddImage(it->second.texture, im(space.toScreen({0, 0})), im(space.toScreen(photo.size)), ImVec2(0, 0),
                     ImVec2(1, 1), IM_COL32(255, 255, 255, int(overlayBlend_ * 255.0f)));
  }
  const FeaturePointSet& points = doc_.fdp().points;
  if (showHairMesh_ && showHair_ &&
      std::all_of(points.hair.begin(), points.hair.end(), [](const auto& p) { return p.has_value(); })) {
    std::array<glm::vec2, kHairPointCount> onScreen{};
    for (size_t k = 0; k < kHairPointCount; ++k) onScreen[k] = space.toScreen(cam.pixelOf(*points.hair[k]));
    const std::vector<uint32_t>& tri = hairTriangles();
    for (size_t t = 0; t + 2 < tri.size(); t += 3)
      for (int e = 0; e < 3; ++e)
        draw->AddLine(im(onScreen[tri[t + size_t(e)]]), im(onScreen[tri[t + size_t((e + 1) % 3)]]),
                      IM_COL32(90, 160, 255, 70));
  }
  const std::vector<FdpId>* group = groupFilter_ >= 0 ? &pointGroups()[size_t(groupFilter_)].points : nullptr;
  for (FdpId id : candidates) {
    const auto& p = points[id];
    if (!p) continue;
    const glm::vec2 s = space.toScreen(cam.pixelOf(*p));
    const bool selected = std::find(selection_.begin(), selection_.end(), id) != selection_.end();
    const bool dim = group && std::find(group->begin(), group->end(), id) == group->end();
    const bool hair = isHairPoint(id);
    const int alpha = dim ? 60 : 255;
    const ImU32 fill = selected ? IM_COL32(255, 220, 40, 255)
                       : hair   ? IM_COL32(80, 150, 255, alpha)
                                : IM_COL32(60, 230, 120, alpha);
    draw->AddCircleFilled(im(s), selected ? 4.5f : 3.0f, fill);
    draw->AddCircle(im(s), selected ? 4.5f : 3.0f, IM_COL32(0, 0, 0, alpha / 2));
    if (selected && selection_.size() <= 12) draw->AddText(im(s + glm::vec2(6, -6)), fill, toString(id).c_str());
  }
  if (boxStart_) {
    draw->AddRectFilled(im(*boxStart_), im(mouse), IM_COL32(255, 220, 40, 30));
    draw->AddRect(im(*boxStart_), im(mouse), IM_COL32(255, 220, 40, 200));
  }
  if (ImGui::IsItemHovered()) {
    if (const auto hit = pick(points, candidates, cam, space.toPixel(mouse), kPickRadius / space.ui.zoom)) {
      ImGui::BeginTooltip();
      ImGui::Text("%s  %s", toString(*hit).c_str(), describe(*hit).c_str());
      ImGui::EndTooltip();
    }
  }
  draw->PopClipRect();
}

}  // namespace facestyler::editor
