#include "view_canvas.h"

#include "point_groups.h"

#include "hair/hair_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace facestyler::editor {
namespace {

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

// The thesis's 180 hair triangles over the 101 hair points: one topology, whatever the points.
const std::vector<uint32_t>& hairTriangles() {
  static const std::vector<uint32_t> indices = buildHairMesh({}).indices;
  return indices;
}

bool contains(const std::vector<FdpId>& ids, FdpId id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); }

}  // namespace

void ViewCanvas::show(size_t view, CanvasHost& host, const CanvasLook& look) {
  origin_ = gl(ImGui::GetCursorScreenPos());
  avail_ = glm::max(gl(ImGui::GetContentRegionAvail()), glm::vec2(64.0f));
  if (zoom_ <= 0.0f) {  // fit
    zoom_ = std::min(avail_.x / look.photoSize.x, avail_.y / look.photoSize.y);
    pan_ = (avail_ - look.photoSize * zoom_) * 0.5f;
  }
  ImGui::InvisibleButton(
      "canvas", im(avail_),
      ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
  std::vector<FdpId> candidates;
  for (FdpId id : allPoints())
    if (host.pointShown(id)) candidates.push_back(id);
  input(view, host, look, candidates);
  draw(view, host, look, candidates);
}

void ViewCanvas::input(size_t view, CanvasHost& host, const CanvasLook& look, const std::vector<FdpId>& candidates) {
  Document& doc = host.document();
  std::vector<FdpId>& selection = host.selection();
  const bool hovered = ImGui::IsItemHovered();
  ImGuiIO& io = ImGui::GetIO();
  const glm::vec2 mouse = gl(io.MousePos);
  const ViewCamera cam = host.viewCamera(view);
  // Pan and zoom; Alt: the alignment's handles.
  if (hovered && io.MouseWheel != 0.0f) {
    if (io.KeyAlt) {
      const float f = std::pow(1.02f, -io.MouseWheel);
      doc.edit("scale photo of " + doc.project().views[view].name,
               [&](DocumentState& s) { s.project.views[view].imageScale *= f; });
      host.viewsChanged();
    } else {
      const glm::vec2 at = toPixel(mouse);
      zoom_ = std::clamp(zoom_ * std::pow(1.15f, io.MouseWheel), 0.02f, 64.0f);
      pan_ = mouse - origin_ - at * zoom_;
    }
  }
  if (ImGui::IsItemActive() &&
      (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle)))
    pan_ += gl(io.MouseDelta);

  // Click a point (shift/ctrl adds it), drag the selection, or box-select; Alt drags the photograph.
  if (ImGui::IsItemClicked(ImGuiMouseButton_Left)) {
    dragStartMouse_ = mouse;
    if (io.KeyAlt) {
      doc.beginGesture("move photo of " + doc.project().views[view].name);
      host.cancelDrag();
    } else if (const auto hit = pick(doc.fdp().points, candidates, cam, toPixel(mouse), kPickRadius / zoom_)) {
      const bool selected = contains(selection, *hit);
      if (io.KeyShift || io.KeyCtrl) {
        if (!selected) selection.push_back(*hit);
      } else if (!selected) {
        selection = {*hit};
      }
      host.beginDrag(view);
    } else {
      boxStart_ = mouse;
    }
  }
  const std::optional<size_t> dragged = host.draggedView();
  if (ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    const glm::vec2 total = (mouse - dragStartMouse_) / zoom_;
    if (dragged == view) {
      if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) host.dragTo(total);
    } else if (doc.inGesture() && !boxStart_) {
      const glm::vec3 probe = doc.fdp().points[FdpId{9, 3}].value_or(glm::vec3(0.0f));
      doc.updateGesture([&](DocumentState& s) {
        View& v = s.project.views[view];  // the gesture's start: the total drag applies to it
        v.imageTranslate += translateForPixels(v, look.photoSize, total, probe);
      });
    }
  }
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    if (host.draggedView() == view) host.endDrag();
    if (boxStart_) {
      const std::vector<FdpId> boxed = pickBox(doc.fdp().points, candidates, cam, toPixel(*boxStart_), toPixel(mouse));
      if (!io.KeyShift && !io.KeyCtrl) selection.clear();
      for (FdpId id : boxed)
        if (!contains(selection, id)) selection.push_back(id);
      boxStart_.reset();
    } else if (doc.inGesture() && !host.draggedView()) {
      doc.endGesture();
      host.viewsChanged();
    }
  }
}

// The photograph, the head overlay, the hair outline, the points, the box, the tooltip.
void ViewCanvas::draw(size_t view, CanvasHost& host, const CanvasLook& look,
                      const std::vector<FdpId>& candidates) const {
  const glm::vec2 mouse = gl(ImGui::GetIO().MousePos);
  const ViewCamera cam = host.viewCamera(view);
  const std::vector<FdpId>& selection = host.selection();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(im(origin_), im(origin_ + avail_), true);
  if (look.photo) dl->AddImage(look.photo, im(toScreen({0, 0})), im(toScreen(look.photoSize)));
  else
    dl->AddRect(im(toScreen({0, 0})), im(toScreen(look.photoSize)), IM_COL32(120, 120, 120, 255));
  if (look.overlayBlend > 0.0f && look.overlay)
    dl->AddImage(look.overlay, im(toScreen({0, 0})), im(toScreen(look.photoSize)), ImVec2(0, 0), ImVec2(1, 1),
                 IM_COL32(255, 255, 255, int(look.overlayBlend * 255.0f)));
  const FeaturePointSet& points = host.document().fdp().points;
  if (look.hairOutline &&
      std::all_of(points.hair.begin(), points.hair.end(), [](const auto& p) { return p.has_value(); })) {
    std::array<glm::vec2, kHairPointCount> onScreen{};
    for (size_t k = 0; k < kHairPointCount; ++k) onScreen[k] = toScreen(cam.pixelOf(*points.hair[k]));
    const std::vector<uint32_t>& tri = hairTriangles();
    for (size_t t = 0; t + 2 < tri.size(); t += 3)
      for (int e = 0; e < 3; ++e)
        dl->AddLine(im(onScreen[tri[t + size_t(e)]]), im(onScreen[tri[t + size_t((e + 1) % 3)]]),
                    IM_COL32(90, 160, 255, 70));
  }
  for (FdpId id : candidates) {
    const auto& p = points[id];
    if (!p) continue;
    const glm::vec2 s = toScreen(cam.pixelOf(*p));
    const bool selected = contains(selection, id);
    const bool dim = look.group && !contains(*look.group, id);
    const bool hair = isHairPoint(id);
    const int alpha = dim ? 60 : 255;
    const ImU32 fill = selected ? IM_COL32(255, 220, 40, 255)
                       : hair   ? IM_COL32(80, 150, 255, alpha)
                                : IM_COL32(60, 230, 120, alpha);
    dl->AddCircleFilled(im(s), selected ? 4.5f : 3.0f, fill);
    dl->AddCircle(im(s), selected ? 4.5f : 3.0f, IM_COL32(0, 0, 0, alpha / 2));
    if (selected && selection.size() <= 12) dl->AddText(im(s + glm::vec2(6, -6)), fill, toString(id).c_str());
  }
  if (boxStart_) {
    dl->AddRectFilled(im(*boxStart_), im(mouse), IM_COL32(255, 220, 40, 30));
    dl->AddRect(im(*boxStart_), im(mouse), IM_COL32(255, 220, 40, 200));
  }
  if (ImGui::IsItemHovered()) {
    if (const auto hit = pick(points, candidates, cam, toPixel(mouse), kPickRadius / zoom_)) {
      ImGui::BeginTooltip();
      ImGui::Text("%s  %s", toString(*hit).c_str(), describe(*hit).c_str());
      ImGui::EndTooltip();
    }
  }
  dl->PopClipRect();
}

}  // namespace facestyler::editor
