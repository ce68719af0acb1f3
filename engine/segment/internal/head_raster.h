// Inside the segment module only (OpenCV types): a mesh's projection in a
// photograph, filled into an 8-bit mask (255 inside).
#pragma once

#include "projection/view_projection.h"
#include "mesh/triangle_mesh.h"

#include <opencv2/core.hpp>

namespace facestyler::segment_detail {

// A pixel of the photograph (uv x photoSize) lands at (pixel - origin) x scale in the mask.
cv::Mat rasterizeMesh(const TriangleMesh& mesh, const ViewProjection& view, glm::vec2 photoSize, cv::Size maskSize,
                      glm::vec2 origin = glm::vec2(0.0f), glm::vec2 scale = glm::vec2(1.0f));

}  // namespace facestyler::segment_detail
