#include "segment/internal/head_raster.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace facestyler::segment_detail {

cv::Mat rasterizeMesh(const TriangleMesh& mesh, const ViewProjection& view, glm::vec2 photoSize, cv::Size maskSize,
                      glm::vec2 origin, glm::vec2 scale) {
  cv::Mat mask = cv::Mat::zeros(maskSize, CV_8U);
  std::vector<cv::Point> tri(3);
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    for (size_t c = 0; c < 3; ++c) {
      const glm::vec2 p =
          (view.textureCoordinate(mesh.vertices[mesh.indices[t + c]].position) * photoSize - origin) * scale;
      tri[c] = cv::Point(int(std::lround(p.x)), int(std::lround(p.y)));
    }
    cv::fillConvexPoly(mask, tri, cv::Scalar(255));
  }
  return mask;
}

}  // namespace facestyler::segment_detail
