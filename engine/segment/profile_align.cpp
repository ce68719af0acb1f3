#include "segment/profile_align.h"

#include "projection/view_projection.h"
#include "segment/internal/head_raster.h"
#include "segment/person_mask.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace facestyler {
namespace {

// Where a view puts the head's profile points, and where the silhouette has them.
struct ProfileMeasure {
  bool found = false;
  float headPx = 0.0f;                  // the head's projected height (11.4 to 2.1)
  glm::vec2 nose{0.0f}, hairTop{0.0f};  // the head's projection: the nose tip, the top of the hair
  float noseX = 0.0f, noseRow = 0.0f;   // the silhouette's nose tip
  float topRow = 0.0f;                  // the silhouette's top
};

// The first row with person pixels in the columns [x0, x1), or -1.
int firstPersonRow(const Image8& mask, int x0, int x1) {
  for (int y = 0; y < mask.height; ++y)
    for (int x = std::max(0, x0); x < std::min(mask.width, x1); ++x)
      if (isPerson(mask.at(x, y))) return y;
  return -1;
}

ProfileMeasure measure(const View& view, const Image8& mask, const GenericHead& head, std::optional<float> hairTopY) {
  ProfileMeasure m;
  const glm::vec2 size(float(mask.width), float(mask.height));
  const ViewProjection vp = makeViewProjection(view, mask.width, mask.height);
  auto px = [&](const glm::vec3& p) { return vp.textureCoordinate(p) * size; };
  // Which way the face looks in this image: where +z (the face's direction) goes.
  const float faceSide = glm::dot(glm::vec3(0, 0, 1), vp.right) >= 0.0f ? 1.0f : -1.0f;
  const glm::vec2 top = px(head.point({11, 4})), chin = px(head.point({2, 1}));
  m.nose = px(head.point({9, 3}));
  m.headPx = chin.y - top.y;
  if (!(m.headPx > 8.0f)) return m;
  // The top of the hair: as high as the front's silhouette has it, else the
  // generic 11.5 - 11.4 thickness over the skull.
  if (hairTopY) {
    const glm::vec3 skull = head.point({11, 4});
    m.hairTop = px(glm::vec3(skull.x, *hairTopY, skull.z));
  } else {
    m.hairTop = top - glm::vec2(0.0f, glm::length(px(head.point({11, 5})) - top));
  }

  // The person's top: the first row with person pixels within the head's reach.
  const int x0 = std::max(0, int(std::min(m.nose.x, top.x) - 0.8f * m.headPx));
  const int x1 = std::min(mask.width, int(std::max(m.nose.x, top.x) + 0.8f * m.headPx));
  const int topRow = firstPersonRow(mask, x0, x1);
  if (topRow < 0) return m;
  m.topRow = float(topRow);
  // The nose: the most forward person pixels in the rows from the eyes to the
  // mouth (placed below the silhouette's top as the head has them below its
  // own); its row is the middle of the rows within a pixel of the most forward.
  const float eyeRow = m.topRow + (px(head.point({3, 5})).y - m.hairTop.y);
  const float mouthRow = m.topRow + (px(head.point({8, 1})).y - m.hairTop.y);
  const int y0 = std::max(0, int(eyeRow)), y1 = std::min(mask.height, int(mouthRow));
  std::vector<float> forward(size_t(std::max(0, y1 - y0)), -1e9f);  // per row, in the face's direction
  float best = -1e9f;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      if (!isPerson(mask.at(x, y))) continue;
      const float f = faceSide * (float(x) + 0.5f);
      forward[size_t(y - y0)] = std::max(forward[size_t(y - y0)], f);
      best = std::max(best, f);
    }
  if (best <= -1e8f) return m;
  float rows = 0.0f, count = 0.0f;
  for (size_t i = 0; i < forward.size(); ++i)
    if (forward[i] >= best - 1.0f) {
      rows += float(y0 + int(i)) + 0.5f;
      count += 1.0f;
    }
  m.noseX = faceSide * best;
  m.noseRow = rows / count;
  m.found = true;
  return m;
}

}  // namespace

std::optional<float> silhouetteTopHeight(const View& front, const Image8& mask, const GenericHead& head) {
  if (mask.empty()) return std::nullopt;
  const glm::vec2 size(float(mask.width), float(mask.height));
  const ViewProjection vp = makeViewProjection(front, mask.width, mask.height);
  const glm::vec3 skull = head.point({11, 4});
  const glm::vec2 top = vp.textureCoordinate(skull) * size, chin = vp.textureCoordinate(head.point({2, 1})) * size;
  const float headPx = glm::length(chin - top);
  if (!(headPx > 8.0f)) return std::nullopt;
  const int row = firstPersonRow(mask, int(top.x - 0.8f * headPx), int(top.x + 0.8f * headPx));
  if (row < 0) return std::nullopt;
  // The silhouette's top, back along its ray to the skull's depth.
  glm::vec3 origin, direction;
  vp.ray(glm::vec2(top.x, float(row)) / size, origin, direction);
  if (std::abs(direction.z) < 1e-4f) return std::nullopt;
  const float t = (skull.z - origin.z) / direction.z;
  return origin.y + t * direction.y;
}

namespace {

// Scale and position at the view's own roll.
ProfileAlignment alignAtRoll(const View& view, const Image8& mask, const GenericHead& head,
                             std::optional<float> hairTopY) {
  ProfileAlignment out;
  out.view = view;
  if (mask.empty()) return out;
  // Scale (only with the front's silhouette top: the generic hair thickness
  // is no measure of a person's): the top of the hair to the tip of the nose,
  // as tall in the photo as in the head's projection. Each step moves the
  // rows the nose is looked for in, so it is measured again at the new scale.
  View scaled = view;
  ProfileMeasure m = measure(scaled, mask, head, hairTopY);
  if (!m.found) return out;
  for (int step = 0; hairTopY && step < 3; ++step) {
    const float predicted = m.nose.y - m.hairTop.y, measured = m.noseRow - m.topRow;
    const float ratio = measured / predicted;
    if (!(predicted > 4.0f) || !(ratio > 0.5f && ratio < 2.0f)) return out;  // not a profile of this head
    scaled.imageScale /= ratio;
    m = measure(scaled, mask, head, hairTopY);
    if (!m.found) return out;
    if (std::abs(ratio - 1.0f) < 0.002f) break;
  }
  out.scale = view.imageScale.y / scaled.imageScale.y;
  // Position: the nose tip horizontally, the top of the hair vertically.
  out.shiftPixels = {m.noseX - m.nose.x, m.topRow - m.hairTop.y};
  if (glm::length(out.shiftPixels) > 0.6f * m.headPx) return out;  // not a profile of this head
  // Moving the image plane by d (model units) moves the head's projection by
  // -d turned back by the image's rotation (x to the right, y up; image rows
  // grow downwards).
  const float unitsPerPixel = std::abs(scaled.imageScale.y) / float(mask.height);
  const float a = glm::radians(scaled.imageRotate);
  const glm::vec2 d = glm::vec2(out.shiftPixels.x, -out.shiftPixels.y) * unitsPerPixel;
  out.view = scaled;
  out.view.imageTranslate -= glm::vec2(std::cos(a) * d.x - std::sin(a) * d.y, std::sin(a) * d.x + std::cos(a) * d.y);
  out.aligned = true;
  return out;
}

// How far the head's profile is from the silhouette's, in pixels: the mean
// distance between their most forward points in the rows from the eyes to the
// chin (the face's own line: forehead, nose, lips, chin; no hair in front of it).
float profileMismatch(const View& view, const Image8& mask, const GenericHead& head) {
  const ViewProjection vp = makeViewProjection(view, mask.width, mask.height);
  const glm::vec2 size(float(mask.width), float(mask.height));
  const cv::Mat projected = segment_detail::rasterizeMesh(head.skin, vp, size, cv::Size(mask.width, mask.height));
  const bool faceRight = glm::dot(glm::vec3(0, 0, 1), vp.right) >= 0.0f;
  const int y0 = std::max(0, int(vp.textureCoordinate(head.point({3, 5})).y * size.y));
  const int y1 = std::min(mask.height, int(vp.textureCoordinate(head.point({2, 10})).y * size.y));
  auto forward = [&](auto&& inside, int y) {
    if (faceRight) {
      for (int x = mask.width - 1; x >= 0; --x)
        if (inside(x, y)) return float(x);
    } else {
      for (int x = 0; x < mask.width; ++x)
        if (inside(x, y)) return float(mask.width - 1 - x);
    }
    return -1.0f;
  };
  double sum = 0.0;
  int rows = 0;
  for (int y = y0; y < y1; ++y) {
    const float h = forward([&](int x, int yy) { return projected.at<uchar>(yy, x) != 0; }, y);
    const float p = forward([&](int x, int yy) { return isPerson(mask.at(x, yy)); }, y);
    if (h < 0.0f || p < 0.0f) continue;
    sum += std::abs(double(h - p));
    ++rows;
  }
  return rows >= 8 ? float(sum / rows) : 1e9f;
}

}  // namespace

ProfileAlignment alignProfile(const View& view, const Image8& mask, const GenericHead& head,
                              std::optional<float> hairTopY, float maxRoll) {
  // The roll: a side photograph may be turned in its plane (the head tipped
  // forward or back, or the camera held crooked). Each roll within maxRoll
  // degrees of the view's (in steps of 3, then 1.5 and 0.75 about the best)
  // is aligned, and the one whose profile meets the silhouette's best is
  // kept; the view's own roll stays unless another is clearly better (a
  // person's profile is not the generic head's, so mismatches of shape must
  // not turn a level photograph). The search runs on the silhouette at most 450
  // pixels tall; the roll found is refined to an eighth of a degree at full
  // size.
  struct Candidate {
    ProfileAlignment a;
    float mismatch = 1e9f;
  };
  if (mask.empty()) return alignAtRoll(view, mask, head, hairTopY);
  // A roll is tried by turning the silhouette back by it about the image's
  // centre (where the view's own rotation turns: turning the photograph by r
  // is the view's imageRotate r with the same scale and position) and aligning
  // the level view on that: the profile's rows, its most forward point and its
  // top are then where a level photograph has them.
  View level = view;
  level.imageRotate = 0.0f;
  if (!(maxRoll > 0.0f) && view.imageRotate == 0.0f) return alignAtRoll(view, mask, head, hairTopY);  // nothing to turn
  cv::Mat person(mask.height, mask.width, CV_8U);
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x) person.at<uchar>(y, x) = isPerson(mask.at(x, y)) ? 255 : 0;
  auto tryRoll = [&](const cv::Mat& silhouette, float roll) {
    Image8 image(silhouette.cols, silhouette.rows);
    cv::Mat turned;  // a new image: warpAffine must not write over the silhouette it reads
    if (roll != 0.0f) {
      const cv::Point2f centre(0.5f * float(silhouette.cols), 0.5f * float(silhouette.rows));
      cv::warpAffine(silhouette, turned, cv::getRotationMatrix2D(centre, double(roll), 1.0), silhouette.size(),
                     cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(0));
    } else {
      turned = silhouette;
    }
    for (int y = 0; y < turned.rows; ++y)
      for (int x = 0; x < turned.cols; ++x) {
        uint8_t* p = image.at(x, y);
        p[0] = p[1] = p[2] = turned.at<uchar>(y, x);
        p[3] = 255;
      }
    Candidate c{alignAtRoll(level, image, head, hairTopY)};
    if (c.a.aligned) c.mismatch = profileMismatch(c.a.view, image, head);
    c.a.view.imageRotate = roll;
    c.a.roll = roll - view.imageRotate;
    return c;
  };
  // At the view's own roll, at full size.
  const auto kept = [&] {
    ProfileAlignment a =
        view.imageRotate == 0.0f ? alignAtRoll(view, mask, head, hairTopY) : tryRoll(person, view.imageRotate).a;
    a.roll = 0.0f;
    if (!a.aligned) a.view = view;
    return a;
  };
  if (!(maxRoll > 0.0f)) return kept();
  cv::Mat small = person;
  if (mask.height > 450) {
    const double k = 450.0 / double(mask.height);
    cv::resize(person, small, cv::Size(std::max(1, int(std::lround(mask.width * k))), 450), 0, 0, cv::INTER_AREA);
    cv::threshold(small, small, 127, 255, cv::THRESH_BINARY);
  }
  // Keeps in `best` / `bestRoll` the better of them and the rolls `step` either
  // side of it, the step halved down to `finest`.
  auto refine = [&](const cv::Mat& silhouette, Candidate& best, float& bestRoll, float step, float finest) {
    for (; step >= finest; step *= 0.5f) {
      const float around = bestRoll;
      for (const float roll : {around - step, around + step}) {
        Candidate c = tryRoll(silhouette, roll);
        if (c.mismatch < best.mismatch) {
          best = std::move(c);
          bestRoll = roll;
        }
      }
    }
  };
  const Candidate own = tryRoll(small, view.imageRotate);
  if (!own.a.aligned) return kept();
  Candidate best = own;
  float bestRoll = view.imageRotate;
  for (float roll = -3.0f * std::floor(maxRoll / 3.0f); roll <= maxRoll; roll += 3.0f) {
    if (roll == 0.0f) continue;
    Candidate c = tryRoll(small, view.imageRotate + roll);
    if (c.mismatch < best.mismatch) {
      best = std::move(c);
      bestRoll = view.imageRotate + roll;
    }
  }
  refine(small, best, bestRoll, 1.5f, 0.75f);  // halfway to the neighbours, twice
  // Clearly better: half the mismatch or less, and a close fit (the profiles
  // within 0.8% of the image height on average, some 3 mm where the head
  // fills half of it). A profile unlike the head's fits no roll closely, and
  // a roll that only fits it less badly is not trusted.
  const bool clear = best.mismatch < 0.5f * own.mismatch && best.mismatch < 0.008f * float(small.rows);
  if (bestRoll == view.imageRotate || !clear) return kept();
  // At full size, down to an eighth of a degree.
  Candidate full = tryRoll(person, bestRoll);
  refine(person, full, bestRoll, 0.375f, 0.125f);
  if (!full.a.aligned) return kept();
  return full.a;
}

}  // namespace facestyler
