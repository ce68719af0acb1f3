#include "segment/person_colours.h"

#include "segment/internal/head_raster.h"
#include "segment/person_mask.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace facestyler {

PersonColours samplePersonColours(const Image8& photo, const ViewProjection& view, const GenericHead& head) {
  const glm::vec2 size(float(photo.width), float(photo.height));
  auto px = [&](FdpId id) { return view.textureCoordinate(head.point(id)) * size; };
  PersonColours out;
  // Skin: discs on the cheeks and the nose bridge, a tenth of the eye-to-mouth distance wide.
  const glm::vec2 eyes = 0.5f * (px({3, 5}) + px({3, 6})), mouth = 0.5f * (px({8, 3}) + px({8, 4}));
  const float r = std::max(2.0f, 0.2f * glm::length(mouth - eyes));
  const glm::vec2 centres[] = {px({5, 1}), px({5, 2}), px({9, 12})};
  out.skin = medianColour(
      photo,
      [&](int x, int y) {
        const glm::vec2 p(float(x) + 0.5f, float(y) + 0.5f);
        for (const glm::vec2& c : centres)
          if (glm::length(p - c) < (c == centres[2] ? 0.5f * r : r)) return true;
        return false;
      },
      16);
  // Hair: above the hairline, or beside the head above the eyes, and outside the skin's outline
  // (a bald head's skull reads as skin, not hair).
  const cv::Mat skin = segment_detail::rasterizeMesh(head.skin, view, size, cv::Size(photo.width, photo.height));
  const float hairline = px({11, 1}).y, eyeLine = eyes.y;
  const float faceLeft = std::min(px({3, 7}).x, px({3, 12}).x), faceRight = std::max(px({3, 7}).x, px({3, 12}).x);
  out.hair = medianColour(
      photo,
      [&](int x, int y) {
        const float fy = float(y) + 0.5f, fx = float(x) + 0.5f;
        if (fy < hairline)
          return true;  // above the hairline: hair (or a bald skull: skin-coloured hair is right there too)
        return fy < eyeLine && (fx < faceLeft || fx > faceRight) && skin.at<uchar>(y, x) == 0;
      },
      64);
  if (!out.hair) out.hair = out.skin;
  return out;
}

}  // namespace facestyler
