#include "iris/iris.h"

#include "image/resample.h"

#include "core/error.h"
#include "head/eyelid_contour.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace facestyler {

IrisResult extractIris(const Image8& photo, const ViewProjection& front, const FeaturePointSet& points, int size) {
  if (photo.empty()) throw Error(ErrorKind::InvalidInput, "iris: the front view has no photograph");
  auto px = [&](FdpId id) {
    const glm::vec2 uv = front.textureCoordinate(points.at(id));
    return glm::vec2(uv.x * float(photo.width), uv.y * float(photo.height));
  };
  const glm::vec2 pupil = px({3, 5});
  const glm::vec2 upper = px({3, 1}), lower = px({3, 3});
  const glm::vec2 outer = px({3, 7}), inner = px({3, 11});
  const float radius = 0.5f * glm::length(upper - lower);
  if (!(radius >= 1.0f) || !std::isfinite(radius))
    throw Error(ErrorKind::InvalidInput, "iris: the left eye's eyelids (3.1, 3.3) are less than 2 pixels apart");
  const EyeOpening opening(outer, upper, inner, lower);
  auto visible = [&](glm::vec2 p) {
    return opening.contains(p) && p.x >= 0 && p.y >= 0 && p.x < float(photo.width) && p.y < float(photo.height);
  };

  // Sample the disc in polar rings; average the visible samples of each ring.
  const int rings = std::max(8, size / 2), sectors = 256;
  std::vector<glm::vec4> ringSum(size_t(rings), glm::vec4(0.0f));
  std::vector<int> ringCount(size_t(rings), 0);
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < sectors; ++s) {
      const float rho = (float(r) + 0.5f) / float(rings) * radius;
      const float th = 2.0f * std::numbers::pi_v<float> * float(s) / float(sectors);
      const glm::vec2 p = pupil + rho * glm::vec2(std::cos(th), std::sin(th));
      if (!visible(p)) continue;
      ringSum[size_t(r)] += sampleBilinear(photo, p);
      ringCount[size_t(r)]++;
    }
  for (int r = 1; r < rings; ++r)  // rings hidden all round borrow from the ring inside
    if (ringCount[size_t(r)] == 0 && ringCount[size_t(r - 1)] > 0) {
      ringSum[size_t(r)] = ringSum[size_t(r - 1)] / float(ringCount[size_t(r - 1)]);
      ringCount[size_t(r)] = 1;
    }
  for (int r = rings - 1; r-- > 0;)
    if (ringCount[size_t(r)] == 0 && ringCount[size_t(r + 1)] > 0) {
      ringSum[size_t(r)] = ringSum[size_t(r + 1)] / float(ringCount[size_t(r + 1)]);
      ringCount[size_t(r)] = 1;
    }

  IrisResult result;
  result.iris = Image8(size, size);
  size_t seen = 0, inDisc = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const glm::vec2 d((float(x) + 0.5f) / float(size) * 2.0f - 1.0f, (float(y) + 0.5f) / float(size) * 2.0f - 1.0f);
      const float rho = std::min(glm::length(d), 1.0f);
      const glm::vec2 p = pupil + d * radius;
      glm::vec4 color;
      const int ring = std::min(rings - 1, int(rho * float(rings)));
      const glm::vec4 symmetric = ringCount[size_t(ring)] ? ringSum[size_t(ring)] / float(ringCount[size_t(ring)])
                                                          : glm::vec4(90, 60, 40, 255);
      if (glm::length(d) <= 1.0f) {
        ++inDisc;
        if (visible(p)) {
          color = sampleBilinear(photo, p);
          ++seen;
        } else {
          color = symmetric;
        }
      } else {
        color = symmetric;  // corners: the iris rim continued
      }
      uint8_t* o = result.iris.at(x, y);
      for (int c = 0; c < 3; ++c) o[c] = uint8_t(std::clamp(color[c] + 0.5f, 0.0f, 255.0f));
      o[3] = 255;
    }
  result.visibleFraction = inDisc ? double(seen) / double(inDisc) : 0.0;
  return result;
}

}  // namespace facestyler
