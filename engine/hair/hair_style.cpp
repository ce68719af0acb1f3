#include "hair/hair_style.h"

#include "image/colour.h"
#include "segment/person_mask.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace facestyler {
namespace {

float earTop(const GenericHead& h) { return 0.5f * (h.point({10, 1}).y + h.point({10, 2}).y); }
float earLobe(const GenericHead& h) { return 0.5f * (h.point({10, 5}).y + h.point({10, 6}).y); }

}  // namespace

std::string_view toString(HairLength length) {
  switch (length) {
    case HairLength::Short: return "short (to the nape)";
    case HairLength::Jaw: return "to the jaw";
    case HairLength::Neck: return "to the neck";
    case HairLength::Shoulders: return "to the shoulders";
  }
  return "short";
}

HairStyle defaultHairStyle(const GenericHead& head) {
  HairStyle s;
  s.bottomY = earLobe(head) - 0.006f;
  s.evidence = "no photograph to read: short hair";
  return s;
}

namespace {

// The front photograph as the hair is read from it: colours in Lab, the
// person's pixels, the head's feature points in pixels.
struct HairReader {
  const Image8& photo;
  bool masked;
  const ViewProjection& view;
  const GenericHead& head;
  glm::vec3 hairLab, skinLab;
  glm::vec3 labAt(int x, int y) const {
    const uint8_t* p = photo.at(x, y);
    return srgbToLab(glm::vec3(p[0], p[1], p[2]) / 255.0f);
  }
  bool person(int x, int y) const { return !masked || isPerson(photo.at(x, y)); }
  glm::vec2 px(FdpId id) const {
    return view.textureCoordinate(head.point(id)) * glm::vec2(float(photo.width), float(photo.height));
  }
  float faceHeight() const { return std::max(4.0f, glm::length(px({2, 1}) - px({11, 1}))); }
};

// Bald: above the hairline, within the forehead's width, the person is skin.
bool scalpIsSkin(const HairReader& r) {
  const glm::vec2 hairline = r.px({11, 1});
  const float browWidth = std::abs(r.px({11, 2}).x - r.px({11, 3}).x);
  const float faceHeight = r.faceHeight();
  size_t skinLike = 0, sampled = 0;
  for (int y = int(hairline.y - 0.25f * faceHeight); y < int(hairline.y - 0.03f * faceHeight); y += 2)
    for (int x = int(hairline.x - 0.3f * browWidth); x < int(hairline.x + 0.3f * browWidth); x += 2) {
      if (x < 0 || y < 0 || x >= r.photo.width || y >= r.photo.height || !r.person(x, y)) continue;
      const glm::vec3 lab = r.labAt(x, y);
      ++sampled;
      skinLike += deltaE2000(lab, r.skinLab) < std::min(10.0f, deltaE2000(lab, r.hairLab));
    }
  return r.masked && sampled > 20 && double(skinLike) > 0.7 * double(sampled) &&
         deltaE2000(r.hairLab, r.skinLab) < 12.0f;
}

// Length: the lowest row beside the face (outside the skin's outline, inside
// the person's) whose pixels are mostly the hair's colour; -1 for none.
float lowestHairRow(const HairReader& r) {
  const Image8& photo = r.photo;
  const float faceWidth = std::max(4.0f, std::abs(r.px({10, 1}).x - r.px({10, 2}).x));
  struct Span {
    float lo = 1e30f, hi = -1e30f;
  };
  const int rows = 160;
  const float top = r.px({10, 1}).y < r.px({10, 2}).y ? std::min(r.px({10, 1}).y, r.px({10, 2}).y) : r.px({10, 1}).y;
  const float bottom = r.px({2, 1}).y + 0.9f * r.faceHeight();
  const glm::vec2 size(float(photo.width), float(photo.height));
  std::vector<Span> silhouette(static_cast<size_t>(rows));
  auto rowOf = [&](float y) { return int((y - top) / (bottom - top) * float(rows)); };
  for (const Vertex& v : r.head.skin.vertices) {
    const glm::vec2 p = r.view.textureCoordinate(v.position) * size;
    const int row = rowOf(p.y);
    if (row < 0 || row >= rows) continue;
    silhouette[size_t(row)].lo = std::min(silhouette[size_t(row)].lo, p.x);
    silhouette[size_t(row)].hi = std::max(silhouette[size_t(row)].hi, p.x);
  }
  auto hairLike = [&](int x, int y) {
    return deltaE2000(r.labAt(x, y), r.hairLab) < std::min(22.0f, 0.8f * deltaE2000(r.labAt(x, y), r.skinLab));
  };
  float lowest = -1.0f;  // image row the hair reaches
  int gap = 0;
  for (int row = 0; row < rows; ++row) {
    const Span s = silhouette[size_t(row)];
    if (s.hi < s.lo) continue;
    const int y = int(top + (float(row) + 0.5f) / float(rows) * (bottom - top));
    if (y < 0 || y >= photo.height) continue;
    // The person's extent on this row near the head; shoulders (far wider) end the search.
    int left = int(s.lo), right = int(s.hi);
    const int reach = int(0.5f * faceWidth);
    while (left > 0 && int(s.lo) - left < reach && r.person(left - 1, y)) --left;
    while (right + 1 < photo.width && right - int(s.hi) < reach && r.person(right + 1, y)) ++right;
    if (r.masked && (int(s.lo) - left >= reach || right - int(s.hi) >= reach) && y > int(r.px({2, 1}).y)) break;
    size_t hairy = 0, band = 0;
    const int margin = std::max(1, int(0.02f * faceWidth));
    for (int x = left; x < int(s.lo) - margin; ++x, ++band) hairy += hairLike(x, y);
    for (int x = int(s.hi) + margin + 1; x <= right; ++x, ++band) hairy += hairLike(x, y);
    if (band >= size_t(std::max(2.0f, 0.04f * faceWidth)) && double(hairy) >= 0.35 * double(band)) {
      lowest = float(y);
      gap = 0;
    } else if (lowest >= 0.0f && ++gap > rows / 12) {
      break;
    }
  }
  return lowest;
}

// The length the hair's lowest image row makes, in model height along the
// face's vertical (the eyes to the chin), and whether it covers the ears.
void lengthFromRow(HairStyle& style, const HairReader& r, float lowest) {
  const GenericHead& head = r.head;
  const float eyeRow = 0.5f * (r.px({3, 5}).y + r.px({3, 6}).y), chinRow = r.px({2, 1}).y;
  const float eyeY = 0.5f * (head.point({3, 5}).y + head.point({3, 6}).y), chinY = head.point({2, 1}).y;
  const float perRow = (eyeY - chinY) / std::max(1.0f, chinRow - eyeRow);
  const float reached = eyeY - (lowest - eyeRow) * perRow;
  style.overEars = reached < earTop(head) - 0.012f;
  float neckBottom = 1e30f;
  for (const Vertex& v : head.skin.vertices) neckBottom = std::min(neckBottom, v.position.y);
  if (reached >= earLobe(head)) {
    style.length = HairLength::Short;
    style.bottomY = earLobe(head) - 0.006f;
  } else if (reached >= chinY) {
    style.length = HairLength::Jaw;
    style.bottomY = reached;
  } else if (reached >= chinY - 0.06f) {
    style.length = HairLength::Neck;
    style.bottomY = std::max(reached, neckBottom + 0.01f);
  } else {
    style.length = HairLength::Shoulders;
    style.bottomY = neckBottom + 0.005f;
  }
  style.evidence = "hair beside the face down to " + std::to_string(int(std::lround((eyeY - reached) * 1000.0f))) +
                   " mm below the eyes: " + std::string(toString(style.length)) +
                   (style.overEars ? ", over the ears" : "");
}

}  // namespace

HairStyle estimateHairStyle(const Image8& photo, bool masked, const ViewProjection& view, const GenericHead& head,
                            const std::optional<glm::vec3>& hair, const std::optional<glm::vec3>& skin) {
  HairStyle style = defaultHairStyle(head);
  if (!hair || !skin || photo.empty()) {
    style.evidence = "no hair or skin colour: short hair";
    return style;
  }
  const HairReader reader{photo, masked, view, head, srgbToLab(*hair), srgbToLab(*skin)};
  if (scalpIsSkin(reader)) {
    style.hair = false;
    style.evidence = "the scalp above the hairline is skin: bald";
    return style;
  }
  const float lowest = lowestHairRow(reader);
  if (lowest < 0.0f) {
    style.evidence = "no hair beside the face below the ears: short hair";
    return style;
  }
  lengthFromRow(style, reader, lowest);
  return style;
}

}  // namespace facestyler
