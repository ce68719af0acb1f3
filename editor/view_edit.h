// Editing points in one view: a point has one 3D position, drawn in every
// view where that view's camera puts it. Dragging it in a view moves it in
// the plane through it parallel to that view's image plane (its depth from
// that camera stays), so a move in a side view changes the point's depth as
// the front view sees it. Selections move, scale and rotate about their centre
// in the image. Mirroring repeats an edit on each point's partner across the
// midline (x -> -x).
#pragma once

#include "fdp/feature_point_set.h"
#include "projection/view_projection.h"

#include <glm/glm.hpp>

#include <optional>
#include <span>
#include <vector>

namespace facestyler::editor {

// A view's camera and its photograph's size in pixels (a view without a photo:
// a square of `fallbackSize`).
struct ViewCamera {
  ViewProjection projection;
  glm::vec2 size{1.0f};  // pixels
  // Pixel (x right, y down) of a model-space point.
  glm::vec2 pixelOf(const glm::vec3& p) const { return projection.textureCoordinate(p) * size; }
  // The point on the ray through `pixel` at the depth `p` has from this camera.
  glm::vec3 moveTo(const glm::vec3& p, glm::vec2 pixel) const;
};

ViewCamera makeViewCamera(const View& view, int imageWidth, int imageHeight);

// A 2D transform of the image: about `pivot` (pixels), scaled, rotated
// (radians, anticlockwise as seen), then moved.
struct ImageTransform {
  glm::vec2 pivot{0.0f};
  glm::vec2 translate{0.0f};
  float scale = 1.0f;
  float rotate = 0.0f;
  glm::vec2 apply(glm::vec2 pixel) const;
};

// Applies `t` to `ids` as seen by `camera`; with `mirror`, each partner not
// itself selected moves to the mirror image of its point's new position.
// Missing points are left as they are.
void transformPoints(FeaturePointSet& points, std::span<const FdpId> ids, const ViewCamera& camera,
                     const ImageTransform& t, bool mirror);

// The centre of `ids` in the view (pixels), nullopt if none is present.
std::optional<glm::vec2> selectionCentre(const FeaturePointSet& points, std::span<const FdpId> ids,
                                         const ViewCamera& camera);

// The point nearest to `pixel` within `radius` pixels, among `candidates`.
std::optional<FdpId> pick(const FeaturePointSet& points, std::span<const FdpId> candidates, const ViewCamera& camera,
                          glm::vec2 pixel, float radius);

// The points inside the pixel rectangle spanned by `a` and `b`.
std::vector<FdpId> pickBox(const FeaturePointSet& points, std::span<const FdpId> candidates, const ViewCamera& camera,
                           glm::vec2 a, glm::vec2 b);

}  // namespace facestyler::editor
