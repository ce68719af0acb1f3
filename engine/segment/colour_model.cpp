#include "segment/colour_model.h"

#include "image/colour.h"
#include "segment/person_mask.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>

namespace facestyler {
namespace {

template <typename Select>
ColourModel cluster(const Image8& photo, int x0, int y0, int x1, int y1, int k, Select select) {
  x0 = std::clamp(x0, 0, photo.width);
  x1 = std::clamp(x1, 0, photo.width);
  y0 = std::clamp(y0, 0, photo.height);
  y1 = std::clamp(y1, 0, photo.height);
  const int area = std::max(1, (x1 - x0) * (y1 - y0));
  const int step = std::max(1, int(std::sqrt(double(area) / 4000.0)));
  std::vector<cv::Vec3f> samples;
  for (int y = y0; y < y1; y += step)
    for (int x = x0; x < x1; x += step) {
      if (!select(x, y)) continue;
      const uint8_t* p = photo.at(x, y);
      const glm::vec3 lab = srgbToLab(glm::vec3(p[0], p[1], p[2]) / 255.0f);
      samples.push_back({lab.x, lab.y, lab.z});
    }
  ColourModel model;
  if (samples.size() < 8 * size_t(k)) return model;
  cv::Mat data(int(samples.size()), 3, CV_32F, samples.data()), labels, centres;
  cv::setRNGSeed(5);
  cv::kmeans(data, k, labels, cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 20, 0.5), 2,
             cv::KMEANS_PP_CENTERS, centres);
  for (int i = 0; i < centres.rows; ++i)
    model.centres.push_back({centres.at<float>(i, 0), centres.at<float>(i, 1), centres.at<float>(i, 2)});
  return model;
}

}  // namespace

float ColourModel::distance(const glm::vec3& lab) const {
  float best = 1e9f;
  for (const glm::vec3& c : centres) best = std::min(best, deltaE2000(lab, c));
  return best;
}

ColourModel backgroundColours(const Image8& photo, const ViewProjection& view, const GenericHead& head) {
  const glm::vec2 size(float(photo.width), float(photo.height));
  auto px = [&](FdpId id) { return view.textureCoordinate(head.point(id)) * size; };
  const float width = std::max(8.0f, std::abs(px({10, 1}).x - px({10, 2}).x));
  const glm::vec2 c = 0.5f * (px({10, 1}) + px({10, 2}));
  return cluster(photo, int(c.x - 2.0f * width), int(c.y - 1.2f * width), int(c.x + 2.0f * width),
                 int(c.y + 2.5f * width), 4, [&](int x, int y) { return photo.at(x, y)[3] < 64; });
}

ColourModel clothesColours(const Image8& photo, const ViewProjection& view, const GenericHead& head) {
  const glm::vec2 size(float(photo.width), float(photo.height));
  auto px = [&](FdpId id) { return view.textureCoordinate(head.point(id)) * size; };
  const glm::vec2 chin = px({2, 1});
  const float faceHeight = std::max(8.0f, glm::length(chin - px({11, 1})));
  const float faceWidth = std::max(8.0f, std::abs(px({10, 1}).x - px({10, 2}).x));
  return cluster(photo, int(chin.x - 0.5f * faceWidth), int(chin.y + 0.33f * faceHeight),
                 int(chin.x + 0.5f * faceWidth), int(chin.y + 1.0f * faceHeight), 3, [&](int, int) { return true; });
}

}  // namespace facestyler
