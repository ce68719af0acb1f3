// Inside the segment module only (OpenCV types): a mesh's projection in a
// photograph, filled into an 8-bit mask (255 inside).
#pragma once

#include "projection/view_projection.h"
#include "mesh/triangle_mesh.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace facestyler::segment_detail {

// A pixel of the photograph (uv x photoSize) lands at (pixel - origin) x scale in the mask.
cv::Mat rasterizeMesh(const TriangleMesh& mesh, const ViewProjection& view, glm::vec2 photoSize, cv::Size maskSize,
                      glm::vec2 origin = glm::vec2(0.0f), glm::vec2 scale = glm::vec2(1.0f));

// A disc of radius `r` pixels, for OpenCV's dilate, erode and close.
inline cv::Mat disc(int r) { return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)); }

}  // namespace facestyler::segment_detail
