#include "segment/profile_align.h"

#include "projection/view_projection.h"
#include "segment/person_mask.h"

#include <algorithm>
#include <cmath>

namespace facestyler {

ProfileAlignment alignProfile(const View& view, const Image8& mask, const GenericHead& head) {
  ProfileAlignment out;
  out.view = view;
  if (mask.empty()) return out;
  const glm::vec2 size(float(mask.width), float(mask.height));
  const ViewProjection vp = makeViewProjection(view, mask.width, mask.height);
  auto px = [&](const glm::vec3& p) { return vp.textureCoordinate(p) * size; };
  // Which way the face looks in this image: where +z (the face's direction) goes.
  const float faceSide = glm::dot(glm::vec3(0, 0, 1), vp.right) >= 0.0f ? 1.0f : -1.0f;
  const glm::vec2 nose = px(head.point({9, 3})), top = px(head.point({11, 4})), chin = px(head.point({2, 1}));
  const float headPx = chin.y - top.y;
  if (!(headPx > 8.0f)) return out;

  // The person's top: the first row with person pixels within the head's reach.
  const int x0 = std::max(0, int(std::min(nose.x, top.x) - 0.8f * headPx)), x1 = std::min(mask.width, int(std::max(nose.x, top.x) + 0.8f * headPx));
  int topRow = -1;
  for (int y = 0; y < mask.height && topRow < 0; ++y)
    for (int x = x0; x < x1; ++x)
      if (isPerson(mask.at(x, y))) {
        topRow = y;
        break;
      }
  if (topRow < 0) return out;
  // The hair over the skull: the generic 11.5 - 11.4 thickness, in pixels.
  const float hair = glm::length(px(head.point({11, 5})) - top);
  const float headTop = float(topRow) + hair;
  // The nose: the most forward person pixel in the rows from the eyes to the mouth.
  const float eyeRow = headTop + (px(head.point({3, 5})).y - top.y), mouthRow = headTop + (px(head.point({8, 1})).y - top.y);
  float best = faceSide > 0 ? -1e9f : 1e9f;
  float noseRow = -1.0f;
  for (int y = std::max(0, int(eyeRow)); y < std::min(mask.height, int(mouthRow)); ++y)
    for (int x = x0; x < x1; ++x) {
      if (!isPerson(mask.at(x, y))) continue;
      const float fx = float(x) + 0.5f;
      if ((faceSide > 0 && fx > best) || (faceSide < 0 && fx < best)) {
        best = fx;
        noseRow = float(y) + 0.5f;
      }
    }
  if (noseRow < 0.0f) return out;
  // Horizontal: the nose tip; vertical: the top of the head.
  out.shiftPixels = {best - nose.x, headTop - top.y};
  if (glm::length(out.shiftPixels) > 0.6f * headPx) return out;  // not a profile of this head
  // Moving the image plane by d (model units) moves the head's projection by -d
  // (x to the right, y up; image rows grow downwards).
  const float unitsPerPixel = std::abs(view.imageScale.y) / size.y;
  out.view.imageTranslate -= glm::vec2(out.shiftPixels.x, -out.shiftPixels.y) * unitsPerPixel;
  out.aligned = true;
  return out;
}

}  // namespace facestyler
