// One view's canvas in the Views panel: the photograph with the head overlay,
// the hair outline and the points over it; pan and zoom (the wheel, the right
// or middle button); click, shift/ctrl-click and box selection; dragging the
// selection, or with Alt the photograph (and Alt+wheel its scale). It keeps
// its own pan, zoom and gesture; what it edits it edits through its host.
#pragma once

#include "document.h"
#include "view_edit.h"

#include <imgui.h>

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace facestyler::editor {

// What a canvas acts on: the application.
class CanvasHost {
public:
  virtual ~CanvasHost() = default;
  virtual Document& document() = 0;
  virtual std::vector<FdpId>& selection() = 0;
  virtual ViewCamera viewCamera(size_t view) const = 0;
  virtual bool pointShown(FdpId id) const = 0;
  // A drag of the selection in `view`, by a total of photo pixels.
  virtual void beginDrag(size_t view) = 0;
  virtual void dragTo(glm::vec2 totalPixels) = 0;
  virtual void endDrag() = 0;
  virtual std::optional<size_t> draggedView() const = 0;
  virtual void cancelDrag() = 0;    // a drag given up for the photograph's (Alt)
  virtual void viewsChanged() = 0;  // a view's alignment changed: bake again
};

// What the canvas draws this frame.
struct CanvasLook {
  ImTextureID photo = nullptr;
  glm::vec2 photoSize{1000.0f};   // pixels
  ImTextureID overlay = nullptr;  // the head rendered from this view
  float overlayBlend = 0.0f;
  bool hairOutline = true;                    // the thesis hair mesh's edges
  const std::vector<FdpId>* group = nullptr;  // points outside it drawn dim
};

class ViewCanvas {
public:
  // Lays the canvas out over the panel's free space, handles its input, draws it.
  void show(size_t view, CanvasHost& host, const CanvasLook& look);

private:
  glm::vec2 toScreen(glm::vec2 px) const { return origin_ + pan_ + px * zoom_; }
  glm::vec2 toPixel(glm::vec2 screen) const { return (screen - origin_ - pan_) / zoom_; }
  void input(size_t view, CanvasHost& host, const CanvasLook& look, const std::vector<FdpId>& candidates);
  void draw(size_t view, CanvasHost& host, const CanvasLook& look, const std::vector<FdpId>& candidates) const;

  glm::vec2 origin_{0.0f}, avail_{0.0f};  // this frame's
  glm::vec2 pan_{0.0f};
  float zoom_ = 0.0f;  // 0: fit on first show
  glm::vec2 dragStartMouse_{0.0f};
  std::optional<glm::vec2> boxStart_;
};

}  // namespace facestyler::editor
