#include "head/internal/head_regions.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace facestyler {

std::string_view toString(Region r) {
  static constexpr std::string_view names[] = {"skull",
                                               "forehead",
                                               "left_eyebrow",
                                               "right_eyebrow",
                                               "left_upper_eyelid",
                                               "left_lower_eyelid",
                                               "right_upper_eyelid",
                                               "right_lower_eyelid",
                                               "nose",
                                               "left_cheek",
                                               "right_cheek",
                                               "upper_lip",
                                               "lower_lip",
                                               "jaw",
                                               "left_ear",
                                               "right_ear",
                                               "neck"};
  return size_t(r) < kRegionCount ? names[size_t(r)] : "unknown";
}

namespace {

// Upper or lower lip by the side of the mouth a vertex is on, not by its
// height: each lip vertex takes the lip whose midpoint (8.1 or 8.2) is nearer
// along the skin. The mouth is open (the lip line's sides are apart), so a path
// from one lip to the other goes round a corner, and the lip line's curve, which
// a horizontal cut misreads near the corners, is followed exactly.
void relabelLipsBySide(const GenericHead& head, std::vector<Region>& region) {
  const int32_t up = head.fdpVertex[fdpIndex({8, 1})], low = head.fdpVertex[fdpIndex({8, 2})];
  if (up < 0 || low < 0) return;
  auto isLip = [&](uint32_t v) { return region[v] == Region::UpperLip || region[v] == Region::LowerLip; };
  std::vector<std::vector<uint32_t>> next(head.skin.vertices.size());
  for (size_t t = 0; t + 2 < head.skin.indices.size(); t += 3)
    for (size_t c = 0; c < 3; ++c) {
      const uint32_t a = head.skin.indices[t + c], b = head.skin.indices[t + (c + 1) % 3];
      if (isLip(a) && isLip(b)) {
        next[a].push_back(b);
        next[b].push_back(a);
      }
    }
  std::vector<float> dist(head.skin.vertices.size(), std::numeric_limits<float>::infinity());
  std::vector<Region> side(head.skin.vertices.size(), Region::Count);
  using Item = std::pair<float, uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (auto [seed, r] : {std::pair{uint32_t(up), Region::UpperLip}, std::pair{uint32_t(low), Region::LowerLip}}) {
    dist[seed] = 0.0f;
    side[seed] = r;
    queue.push({0.0f, seed});
  }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    for (uint32_t w : next[v]) {
      const float nd = d + glm::length(head.skin.vertices[v].position - head.skin.vertices[w].position);
      if (nd < dist[w]) {
        dist[w] = nd;
        side[w] = side[v];
        queue.push({nd, w});
      }
    }
  }
  for (size_t v = 0; v < region.size(); ++v)
    if (isLip(uint32_t(v)) && side[v] != Region::Count) region[v] = side[v];
}

}  // namespace

std::vector<Region> labelRegions(const GenericHead& head) {
  auto P = [&](int g, int i) { return head.point({uint8_t(g), uint8_t(i)}); };
  const float mouthY = 0.5f * (P(2, 2).y + P(2, 3).y);
  const float eyeZ = 0.5f * (head.leftEyeCenter.z + head.rightEyeCenter.z);
  const float lipHalf = std::abs(P(8, 3).x) + 0.006f;
  const float earInnerX = std::min(std::abs(P(10, 9).x), std::abs(P(10, 7).x)) - 0.002f;

  std::vector<Region> region(head.skin.vertices.size(), Region::Skull);
  for (size_t i = 0; i < region.size(); ++i) {
    const glm::vec3& p = head.skin.vertices[i].position;
    const float ax = std::abs(p.x);
    const bool left = p.x > 0.0f;
    auto lr = [&](Region l, Region r) { return left ? l : r; };
    const glm::vec3 corner = left ? P(3, 7) : P(3, 12), innerCorner = left ? P(3, 11) : P(3, 8);
    const float eyeHalf = 0.5f * std::abs(corner.x - innerCorner.x) + 0.004f;
    const float eyeCx = 0.5f * (corner.x + innerCorner.x);
    const bool front = p.z > eyeZ - 0.03f;

    if (ax > earInnerX && p.y < P(10, 1).y + 0.004f && p.y > P(10, 5).y - 0.004f && p.z < eyeZ - 0.05f) {
      region[i] = lr(Region::LeftEar, Region::RightEar);
    } else if (std::abs(p.x - eyeCx) < eyeHalf && front && p.y >= (left ? P(3, 1) : P(3, 2)).y - 0.001f &&
               p.y < (left ? P(3, 13) : P(3, 14)).y + 0.003f) {
      region[i] = lr(Region::LeftUpperEyelid, Region::RightUpperEyelid);
    } else if (std::abs(p.x - eyeCx) < eyeHalf && front && p.y <= (left ? P(3, 3) : P(3, 4)).y + 0.001f &&
               p.y > (left ? P(3, 9) : P(3, 10)).y - 0.003f) {
      region[i] = lr(Region::LeftLowerEyelid, Region::RightLowerEyelid);
    } else if (front && std::abs(p.y - (left ? P(4, 3) : P(4, 4)).y) < 0.009f && ax > std::abs(P(4, 1).x) - 0.006f &&
               ax < std::abs(P(4, 5).x) + 0.006f) {
      region[i] = lr(Region::LeftEyebrow, Region::RightEyebrow);
    } else if (ax < std::abs(P(9, 1).x) + 0.004f && p.y > P(9, 15).y - 0.001f && p.y < P(9, 7).y &&
               p.z > P(9, 15).z - 0.012f) {
      region[i] = Region::Nose;
    } else if (ax < lipHalf && p.y >= mouthY && p.y < P(9, 15).y - 0.001f && p.z > P(2, 2).z - 0.035f) {
      region[i] = Region::UpperLip;
    } else if (ax < lipHalf && p.y < mouthY && p.y > P(8, 2).y - 0.008f && p.z > P(2, 3).z - 0.035f) {
      region[i] = Region::LowerLip;
    } else if (p.y < std::min(P(2, 1).y, P(2, 13).y) - 0.008f || (p.z < P(10, 3).z && p.y < P(10, 5).y - 0.015f)) {
      region[i] = Region::Neck;
    } else if (p.y < mouthY - 0.002f && p.z > P(10, 5).z - 0.005f) {
      region[i] = Region::Jaw;
    } else if (p.y < P(9, 7).y && p.y >= mouthY - 0.002f && p.z > P(10, 9).z) {
      region[i] = lr(Region::LeftCheek, Region::RightCheek);
    } else if (p.y < P(11, 1).y + 0.004f && p.z > P(11, 1).z - 0.04f && p.y > P(9, 7).y - 0.002f) {
      region[i] = Region::Forehead;
    }
  }
  relabelLipsBySide(head, region);
  return region;
}

}  // namespace facestyler
