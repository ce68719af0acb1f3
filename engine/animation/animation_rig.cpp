#include "animation/animation_rig.h"

#include "core/error.h"
#include "fap/fap_table.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace facestyler {

static_assert(float(FS_ANGLE_UNIT) == Fapu::AU, "animated.vert turns FAP angles by the same AU");
static_assert(FS_FAP_COUNT == kFapCount, "the shaders hold the 68 low-level FAPs");
namespace {

float falloff(float t) { return t >= 1.0f ? 0.0f : (1.0f - t * t) * (1.0f - t * t); }

bool in(Region r, std::initializer_list<Region> set) { return std::find(set.begin(), set.end(), r) != set.end(); }

struct Builder {
  const GenericHead& head;
  std::vector<std::map<int, float>> raw;  // per vertex: FAP -> weight

  glm::vec3 P(int g, int i) const { return head.point({uint8_t(g), uint8_t(i)}); }
  const glm::vec3& pos(size_t v) const { return head.skin.vertices[v].position; }
  Region region(size_t v) const { return head.region[v]; }

  // Radial influence around the FAP's feature point, inside `regions`.
  void radial(int fapNumber, float radius, std::initializer_list<Region> regions) {
    const glm::vec3 c = head.point(fap(fapNumber).point);
    for (size_t v = 0; v < raw.size(); ++v) {
      if (!in(region(v), regions)) continue;
      const float w = falloff(glm::length(pos(v) - c) / radius);
      if (w > 0.0f) raw[v][fapNumber] += w;
    }
  }
  void set(int fapNumber, size_t v, float w) {
    if (w > 0.0f) raw[v][fapNumber] = w;
  }
  // Weights of FAPs that push the same flesh the same way add up to at most 1.
  void normalise(std::initializer_list<int> channel) {
    for (auto& m : raw) {
      float sum = 0.0f;
      for (int f : channel)
        if (auto it = m.find(f); it != m.end()) sum += it->second;
      if (sum > 1.0f)
        for (int f : channel)
          if (auto it = m.find(f); it != m.end()) it->second /= sum;
    }
  }
};

// Up to eight (FAP, weight) pairs, in the order given; the rest empty.
shader_abi::VertexInfluences packInfluences(const std::vector<std::pair<int, float>>& list, float headWeight) {
  shader_abi::VertexInfluences inf{};
  for (size_t k = 0; k < std::min<size_t>(8, list.size()); ++k) {
    inf.fap[k / 4][k % 4] = uint32_t(list[k].first);
    inf.weight[k / 4][k % 4] = list[k].second;
  }
  inf.extra.x = headWeight;
  return inf;
}

}  // namespace

float AnimationRig::weight(size_t v, int number) const {
  const auto& inf = influences[v];
  for (int k = 0; k < 8; ++k)
    if (inf.fap[k / 4][k % 4] == uint32_t(number)) return inf.weight[k / 4][k % 4];
  return 0.0f;
}

std::vector<uint32_t> rigVertexOf(const TriangleMesh& skin, const AnimationRig& rig) {
  std::vector<uint32_t> source(skin.vertices.size());
  for (size_t v = 0; v < source.size(); ++v) {
    source[v] = uint32_t(v);
    if (v < rig.influences.size()) continue;
    float best = 1e30f;
    for (size_t w = 0; w < rig.influences.size(); ++w) {
      const float d = glm::length(skin.vertices[w].position - skin.vertices[v].position);
      if (d < best) {
        best = d;
        source[v] = uint32_t(w);
      }
    }
  }
  return source;
}

namespace {

// How each FAP moves what it moves (the shader's rules).
void setRules(AnimationRig& rig, const GenericHead& head) {
  const Fapu& u = rig.fapu;
  auto P = [&](int g, int i) { return head.point({uint8_t(g), uint8_t(i)}); };
  for (const FapInfo& f : faps()) {
    shader_abi::FapRule& r = rig.uniforms.rules[size_t(f.number - 1)];
    if (f.motion == FapMotion::Translate) {
      r.direction = glm::vec4(f.direction, FS_RULE_TRANSLATE);
      r.pivot = glm::vec4(0, 0, 0, u.of(f.unit));
    }
  }
  // Jaw opening (3) rotates the lower face about the jaw joints, in front of the ear lobes.
  const glm::vec3 jawPivot(0.0f, 0.5f * (P(10, 7).y + P(10, 8).y) + 0.006f, 0.5f * (P(10, 7).z + P(10, 8).z) + 0.006f);
  // open_jaw is 2.1's downward motion: per radian the chin drops by its forward distance from the pivot.
  const float jawLever = std::max(P(2, 1).z - jawPivot.z, 0.01f);
  rig.uniforms.rules[2] = {glm::vec4(1, 0, 0, FS_RULE_ROTATE), glm::vec4(jawPivot, u.MNS / jawLever)};
  // Eyelids (19-22) rotate about the eyeball's centre, so they close over it.
  auto lid = [&](int number, const glm::vec3& eye, FdpId margin, float sign) {
    const glm::vec3 m = head.point(margin);
    const float r = std::max(glm::length(glm::vec2(m.y - eye.y, m.z - eye.z)), 1e-4f);
    rig.uniforms.rules[size_t(number - 1)] = {glm::vec4(sign, 0, 0, FS_RULE_ROTATE), glm::vec4(eye, u.IRISD / r)};
  };
  lid(19, head.leftEyeCenter, {3, 1}, 1.0f);
  lid(20, head.rightEyeCenter, {3, 2}, 1.0f);
  lid(21, head.leftEyeCenter, {3, 3}, -1.0f);
  lid(22, head.rightEyeCenter, {3, 4}, -1.0f);
  // Rotations of eyeballs (23-26) and head (48-50) are applied whole in the shader; pupils
  // (29-30) have no geometry to move. The tongue (43-46 translate its tip or body) rolls
  // (47) about its centre line.
  for (int n : {23, 24, 25, 26, 29, 30, 48, 49, 50, 27, 28})
    rig.uniforms.rules[size_t(n - 1)].direction.w = FS_RULE_OFF;
  rig.uniforms.rules[46] = {glm::vec4(0, 0, 1, FS_RULE_ROTATE), glm::vec4(P(6, 2), u.AU)};
  rig.uniforms.headPivot = glm::vec4(P(7, 1), 0.0f);
  rig.uniforms.leftEye = glm::vec4(head.leftEyeCenter, u.ES);
  rig.uniforms.rightEye = glm::vec4(head.rightEyeCenter, u.ES);
}

// The lips', brows', cheeks' and nose's FAPs: radial influences around their
// feature points, inside their regions, confined and normalised.
void radialInfluences(Builder& b, float mw0, float es0) {
  auto P = [&](int g, int i) { return b.P(g, i); };
  using R = Region;
  const std::initializer_list<R> upper = {R::UpperLip, R::LeftCheek, R::RightCheek, R::Nose};
  const std::initializer_list<R> lower = {R::LowerLip, R::Jaw};
  const std::initializer_list<R> corners = {R::UpperLip, R::LowerLip, R::LeftCheek, R::RightCheek, R::Jaw};
  for (int f : {4, 8, 9, 51, 55, 56, 17}) b.radial(f, 0.45f * mw0, upper);
  for (int f : {5, 10, 11, 52, 57, 58, 16}) b.radial(f, 0.45f * mw0, lower);
  for (int f : {6, 7, 12, 13, 53, 54, 59, 60}) b.radial(f, 0.5f * mw0, corners);
  // The lips' reach confined by the head's regions: the nose never, the
  // cheeks only below the nostrils (fading in down to the mouth's corners),
  // so rounding and stretching the lips leaves the nose and the upper cheeks still.
  {
    const float noseBase = P(9, 15).y, cornerY = 0.5f * (P(8, 3).y + P(8, 4).y);
    for (size_t v = 0; v < b.raw.size(); ++v) {
      const Region r = b.region(v);
      float keep = 1.0f;
      if (r == R::Nose) keep = 0.0f;
      else if (r == R::LeftCheek || r == R::RightCheek)
        keep = std::clamp((noseBase - b.pos(v).y) / std::max(noseBase - cornerY, 1e-4f), 0.0f, 1.0f);
      if (keep >= 1.0f) continue;
      for (int f : {4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 16, 17, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60})
        if (auto it = b.raw[v].find(f); it != b.raw[v].end()) it->second *= keep * keep;
    }
  }
  b.normalise({4, 8, 9, 51, 55, 56});
  b.normalise({5, 10, 11, 52, 57, 58});
  b.normalise({6, 53});
  b.normalise({7, 54});
  b.normalise({12, 59});
  b.normalise({13, 60});
  b.radial(18, 0.5f * mw0, {R::Jaw, R::LowerLip});
  const std::initializer_list<R> brows = {R::LeftEyebrow,     R::RightEyebrow,     R::Forehead,
                                          R::LeftUpperEyelid, R::RightUpperEyelid, R::Skull};
  for (int f : {31, 32, 33, 34, 35, 36}) b.radial(f, 0.35f * es0, brows);
  b.normalise({31, 33, 35});
  b.normalise({32, 34, 36});
  b.radial(37, 0.3f * es0, brows);
  b.radial(38, 0.3f * es0, brows);
  b.radial(39, 0.45f * es0, {R::LeftCheek, R::Jaw});
  b.radial(40, 0.45f * es0, {R::RightCheek, R::Jaw});
  b.radial(41, 0.4f * es0, {R::LeftCheek, R::LeftLowerEyelid});
  b.radial(42, 0.4f * es0, {R::RightCheek, R::RightLowerEyelid});
  b.radial(61, 0.25f * es0, {R::Nose, R::LeftCheek});
  b.radial(62, 0.25f * es0, {R::Nose, R::RightCheek});
  b.radial(63, 0.3f * es0, {R::Nose});
  b.radial(64, 0.3f * es0, {R::Nose});
}

// The jaw, the eyelids and the ears: each vertex's weight by its region and place.
void jawLidAndEarInfluences(Builder& b, float mw0) {
  using R = Region;
  const GenericHead& head = b.head;
  auto P = [&](int g, int i) { return b.P(g, i); };
  const float mouthY = 0.5f * (P(2, 2).y + P(2, 3).y);
  for (size_t v = 0; v < b.raw.size(); ++v) {
    const glm::vec3& p = b.pos(v);
    const Region r = b.region(v);
    // Jaw: the lower face, fading through the cheeks and down the neck.
    float jaw = 0.0f;
    // The lower lip rides on the jaw, the upper lip not; towards the corners,
    // where they meet, and beyond them both take the cheeks' weight by height.
    const float belowMouth = std::clamp((mouthY - p.y) / 0.02f, 0.0f, 1.0f);
    const float toCorner = std::min(glm::length(glm::vec2(p - P(8, 3))), glm::length(glm::vec2(p - P(8, 4))));
    const float insideCorners = std::clamp((std::abs(P(8, 3).x) - std::abs(p.x)) / 0.006f, 0.0f, 1.0f);
    const float alongLip = std::clamp(toCorner / (0.25f * mw0), 0.0f, 1.0f) * insideCorners;
    if (r == R::Jaw)  // all of it below the lips; beside them, fading up to the corners' height as the cheeks do
      jaw = std::max(belowMouth, 1.0f - std::clamp((std::abs(p.x) - std::abs(P(8, 3).x)) / 0.012f, 0.0f, 1.0f));
    else if (r == R::LowerLip)
      jaw = belowMouth + (1.0f - belowMouth) * alongLip;
    else if (r == R::UpperLip)
      jaw = belowMouth * (1.0f - alongLip);
    else if (r == R::LeftCheek || r == R::RightCheek)
      jaw = belowMouth;
    else if (r == R::Neck && p.z > P(10, 5).z)
      jaw = std::clamp((p.y - (P(2, 1).y - 0.04f)) / 0.04f, 0.0f, 1.0f);
    b.set(3, v, jaw);
    b.set(14, v, jaw);
    b.set(15, v, jaw);
    // Eyelids: full at the margin, nothing at the fold.
    auto lidWeight = [&](FdpId margin, FdpId fold) {
      const float span = std::abs(head.point(fold).y - head.point(margin).y) + 0.003f;
      return std::clamp(1.0f - std::abs(p.y - head.point(margin).y) / span, 0.0f, 1.0f);
    };
    if (r == R::LeftUpperEyelid) b.set(19, v, lidWeight({3, 1}, {3, 13}));
    if (r == R::RightUpperEyelid) b.set(20, v, lidWeight({3, 2}, {3, 14}));
    if (r == R::LeftLowerEyelid) b.set(21, v, lidWeight({3, 3}, {3, 9}));
    if (r == R::RightLowerEyelid) b.set(22, v, lidWeight({3, 4}, {3, 10}));
    if (r == R::LeftEar) {
      b.set(65, v, 1.0f);
      b.set(67, v, 1.0f);
    }
    if (r == R::RightEar) {
      b.set(66, v, 1.0f);
      b.set(68, v, 1.0f);
    }
  }
}

// Each skin vertex's eight heaviest influences, and how much the head's turn moves it.
void packSkin(AnimationRig& rig, const Builder& b) {
  const GenericHead& head = b.head;
  auto P = [&](int g, int i) { return b.P(g, i); };
  // Head rotation: the head whole, the neck less towards its cut.
  float neckBottom = 1e30f;
  for (const Vertex& v : head.skin.vertices) neckBottom = std::min(neckBottom, v.position.y);
  const float headY = P(7, 1).y - 0.01f;

  rig.influences.resize(b.raw.size());
  for (size_t v = 0; v < b.raw.size(); ++v) {
    std::vector<std::pair<int, float>> list;
    for (const auto& [f, w] : b.raw[v])
      if (w > 0.01f) list.push_back({f, std::min(w, 1.0f)});
    // Heaviest first; the jaw (3) always keeps its place, however light, so
    // no vertex drops out of the jaw's motion where many lip FAPs overlap.
    std::sort(list.begin(), list.end(), [](const auto& x, const auto& y) {
      return std::pair(x.first == 3, x.second) > std::pair(y.first == 3, y.second);
    });
    const float y = b.pos(v).y;
    const float t = std::clamp((y - neckBottom) / std::max(headY - neckBottom, 1e-4f), 0.0f, 1.0f);
    rig.influences[v] = packInfluences(list, t * t * (3.0f - 2.0f * t));
  }
}

// The mouth interior's influences.
void packMouth(AnimationRig& rig) {
  // The mouth interior: lower teeth, the cavity's floor and the tongue ride on
  // the jaw; the tongue FAPs move the tongue, the tip FAPs its front most.
  const MouthInterior& mouth = *rig.mouth;
  rig.mouthInfluences.resize(mouth.mesh.vertices.size());
  for (size_t v = 0; v < mouth.mesh.vertices.size(); ++v) {
    std::vector<std::pair<int, float>> list;
    if (mouth.jaw[v] > 0.0f)
      for (int f : {3, 14, 15}) list.push_back({f, mouth.jaw[v]});
    if (mouth.part[v] == MouthPart::Tongue) {
      list.push_back({46, 1.0f});
      list.push_back({47, 1.0f});
      for (int f : {43, 44, 45})
        if (mouth.tongueTip[v] > 0.01f) list.push_back({f, mouth.tongueTip[v]});
    }
    rig.mouthInfluences[v] = packInfluences(list, 1.0f);  // the mouth turns with the head
  }
}

}  // namespace

AnimationRig buildAnimationRig(const GenericHead& head, std::shared_ptr<const MouthInterior> mouthInterior) {
  AnimationRig rig;
  rig.mouth =
      mouthInterior ? std::move(mouthInterior) : std::make_shared<const MouthInterior>(buildMouthInterior(head));
  rig.fapu = computeFapu(head);
  setRules(rig, head);
  Builder b{head, std::vector<std::map<int, float>>(head.skin.vertices.size())};
  const float mw0 = rig.fapu.MW * 1024.0f, es0 = rig.fapu.ES * 1024.0f;
  radialInfluences(b, mw0, es0);
  jawLidAndEarInfluences(b, mw0);
  packSkin(rig, b);
  packMouth(rig);
  return rig;
}

glm::vec3 deformPoint(glm::vec3 p, const shader_abi::VertexInfluences& inf, const AnimationRig& rig,
                      const FapValues& values) {
  auto rotateAbout = [](glm::vec3 v, glm::vec3 axis, float a) {
    return v * std::cos(a) + glm::cross(axis, v) * std::sin(a) + axis * glm::dot(axis, v) * (1.0f - std::cos(a));
  };
  const float au = Fapu::AU;
  glm::vec3 moved(0.0f);
  for (int k = 0; k < 8; ++k) {
    const uint32_t f = inf.fap[k / 4][k % 4];
    const float w = inf.weight[k / 4][k % 4];
    if (f == 0 || w == 0.0f) continue;
    const shader_abi::FapRule& r = rig.uniforms.rules[f - 1];
    const float amount = values[f - 1] * w * r.pivot.w;
    if (r.direction.w == FS_RULE_TRANSLATE) moved += glm::vec3(r.direction) * amount;
    else if (r.direction.w == FS_RULE_ROTATE) {
      const glm::vec3 d = p - glm::vec3(r.pivot);
      moved += rotateAbout(d, glm::vec3(r.direction), amount) - d;
    }
  }
  p += moved;
  const float hw = inf.extra.x;
  const glm::vec3 pivot(rig.uniforms.headPivot);
  glm::vec3 d = p - pivot;
  d = rotateAbout(d, {1, 0, 0}, values[47] * au * hw);
  d = rotateAbout(d, {0, 1, 0}, values[48] * au * hw);
  d = rotateAbout(d, {0, 0, 1}, values[49] * au * hw);
  return pivot + d;
}

std::vector<glm::vec3> deformSkin(const GenericHead& head, const AnimationRig& rig, const FapValues& values) {
  std::vector<glm::vec3> out(head.skin.vertices.size());
  for (size_t v = 0; v < out.size(); ++v)
    out[v] = deformPoint(head.skin.vertices[v].position, rig.influences[v], rig, values);
  return out;
}

std::vector<glm::vec3> deformMouth(const MouthInterior& mouth, const AnimationRig& rig, const FapValues& values) {
  if (mouth.mesh.vertices.size() != rig.mouthInfluences.size())
    throw Error(ErrorKind::InvalidInput, "the mouth does not match the animation rig");
  std::vector<glm::vec3> out(mouth.mesh.vertices.size());
  for (size_t v = 0; v < out.size(); ++v)
    out[v] = deformPoint(mouth.mesh.vertices[v].position, rig.mouthInfluences[v], rig, values);
  return out;
}

}  // namespace facestyler
