#include "export/internal/head_morphs.h"

#include "export/avatar_shapes.h"
#include "fap/fap_table.h"

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <algorithm>
#include <set>

namespace facestyler {
namespace {

constexpr int kSeriesTerms = 5;
constexpr float kTranslateScale = 1024.0f;  // a translating target is the motion at this value

bool movesAnything(const std::vector<glm::vec3>& offsets) {
  for (const glm::vec3& o : offsets)
    if (glm::dot(o, o) > 1e-16f) return true;
  return false;
}

// The n-th power-series term of FAP f's motion (n = 1 for a translating FAP).
MorphTarget seriesTarget(const std::vector<glm::vec3>& rest,
                         const std::vector<shader_abi::VertexInfluences>& influences, const AnimationRig& rig, int f,
                         int n) {
  const shader_abi::FapRule& r = rig.uniforms.rules[size_t(f - 1)];
  const std::string name = "fap" + std::to_string(f) + "_" + std::string(fap(f).name);
  MorphTarget t;
  t.name = n == 1 ? name : name + "^" + std::to_string(n);
  t.offsets.assign(rest.size(), glm::vec3(0.0f));
  const bool rotate = r.direction.w == FS_RULE_ROTATE;
  t.drive = MorphTarget::Drive{f, n, rotate ? r.pivot.w : 1.0f / kTranslateScale};
  const glm::vec3 k(r.direction);
  // The n-th term of R(a)d - d in a = w x angle: sin's odd terms along k x d,
  // (1 - cos)'s even terms along k x (k x d), with their signs and factorials.
  float factorial = 1.0f;
  for (int i = 2; i <= n; ++i) factorial *= float(i);
  const float sign = (n % 2 == 1) ? ((n / 2) % 2 == 0 ? 1.0f : -1.0f) : ((n / 2) % 2 == 1 ? 1.0f : -1.0f);
  for (size_t v = 0; v < rest.size(); ++v) {
    const auto& inf = influences[v];
    for (int j = 0; j < 8; ++j) {
      if (inf.fap[j / 4][j % 4] != uint32_t(f)) continue;
      const float w = inf.weight[j / 4][j % 4];
      if (!rotate) {
        t.offsets[v] += k * (w * r.pivot.w * kTranslateScale);
        continue;
      }
      const glm::vec3 d = rest[v] - glm::vec3(r.pivot);
      const glm::vec3 along = n % 2 == 1 ? glm::cross(k, d) : glm::cross(k, glm::cross(k, d));
      t.offsets[v] += along * (sign * std::pow(w, float(n)) / factorial);
    }
  }
  return t;
}

}  // namespace

FapValues blinkFaps() {
  FapValues v{};
  for (int f : {19, 20, 21, 22}) v[size_t(f - 1)] = 1024.0f;  // each lid one IRISD: shut
  return v;
}

std::vector<MorphTarget> buildMorphTargets(const std::vector<glm::vec3>& rest,
                                           const std::vector<shader_abi::VertexInfluences>& influences,
                                           const AnimationRig& rig,
                                           const std::function<std::vector<glm::vec3>(const FapValues&)>& deform) {
  std::set<int> used;
  for (const auto& inf : influences)
    for (int k = 0; k < 8; ++k)
      if (inf.fap[k / 4][k % 4] != 0 && inf.weight[k / 4][k % 4] != 0.0f) used.insert(int(inf.fap[k / 4][k % 4]));

  std::vector<MorphTarget> targets;
  for (int f : used) {
    const shader_abi::FapRule& r = rig.uniforms.rules[size_t(f - 1)];
    const int terms = r.direction.w == FS_RULE_TRANSLATE ? 1 : r.direction.w == FS_RULE_ROTATE ? kSeriesTerms : 0;
    for (int n = 1; n <= terms; ++n) {
      MorphTarget t = seriesTarget(rest, influences, rig, f, n);
      if (movesAnything(t.offsets)) targets.push_back(std::move(t));
    }
  }

  auto highLevel = [&](const std::string& name, const FapValues& values) {
    const std::vector<glm::vec3> moved = deform(values);
    MorphTarget t;
    t.name = name;
    t.offsets.resize(rest.size());
    for (size_t v = 0; v < rest.size(); ++v) t.offsets[v] = moved[v] - rest[v];
    if (movesAnything(t.offsets)) targets.push_back(std::move(t));
  };
  // "mpeg4_": the Oculus visemes (avatar_shapes.h) share some of these names.
  for (int v = 1; v <= 14; ++v) highLevel("mpeg4_viseme_" + std::string(visemeName(v)), visemeFaps(v));
  for (int e = 1; e <= 6; ++e) highLevel("expression_" + std::string(expressionName(e)), expressionFaps(e));
  highLevel("blink", blinkFaps());
  return targets;
}

std::vector<MorphTarget> avatarTargets(const std::vector<glm::vec3>& rest,
                                       const std::function<std::vector<glm::vec3>(const FapValues&)>& deform) {
  std::vector<MorphTarget> targets;
  for (const AvatarShape& shape : avatarShapes()) {
    MorphTarget t;
    t.name = shape.name;
    t.avatar = int(&shape - avatarShapes().data());
    t.offsets.assign(rest.size(), glm::vec3(0.0f));
    if (std::any_of(shape.faps.begin(), shape.faps.end(), [](float v) { return v != 0.0f; })) {
      const std::vector<glm::vec3> moved = deform(shape.faps);
      for (size_t v = 0; v < rest.size(); ++v) t.offsets[v] = moved[v] - rest[v];
    }
    targets.push_back(std::move(t));
  }
  return targets;
}

std::vector<int> arkitArcFaps(const AnimationRig& rig) {
  std::vector<int> out;
  for (int f = 1; f <= int(kFapCount); ++f) {
    if (rig.uniforms.rules[size_t(f - 1)].direction.w != FS_RULE_ROTATE) continue;
    for (size_t k = 0; k < kArkitShapeCount; ++k)
      if (avatarShapes()[k].faps[size_t(f - 1)] != 0.0f) {
        out.push_back(f);
        break;
      }
  }
  return out;
}

std::vector<MorphTarget> arkitArcTargets(const std::vector<glm::vec3>& rest,
                                         const std::vector<shader_abi::VertexInfluences>& influences,
                                         const AnimationRig& rig) {
  std::vector<MorphTarget> targets;
  for (int f : arkitArcFaps(rig))
    for (int n = 2; n <= kSeriesTerms; ++n) {
      MorphTarget t = seriesTarget(rest, influences, rig, f, n);
      t.name = "arkit_arc_" + t.name;
      t.arkitArc = true;
      targets.push_back(std::move(t));
    }
  return targets;
}

float arkitArcWeight(const MorphTarget::Drive& d, const std::vector<float>& arkit) {
  double total = 0.0, each = 0.0;
  for (size_t k = 0; k < kArkitShapeCount && k < arkit.size(); ++k) {
    const double a = double(avatarShapes()[k].faps[size_t(d.fap - 1)]) * double(d.scale);
    total += double(arkit[k]) * a;
    each += double(arkit[k]) * std::pow(a, d.power);
  }
  return float(std::pow(total, d.power) - each);
}

std::vector<MorphTarget> eyeLookTargets(const TriangleMesh& eyeball, glm::vec3 centre, bool left) {
  std::vector<MorphTarget> targets;
  for (const AvatarShape& shape : avatarShapes()) {
    if (!shape.turnsEyes()) continue;
    const float yaw = left ? shape.leftYaw : shape.rightYaw, pitch = left ? shape.leftPitch : shape.rightPitch;
    MorphTarget t;
    t.name = shape.name;
    t.avatar = int(&shape - avatarShapes().data());
    // Ry(yaw) Rx(pitch), as the eye joints turn (animated.vert's order).
    const glm::quat r = glm::angleAxis(yaw, glm::vec3(0, 1, 0)) * glm::angleAxis(pitch, glm::vec3(1, 0, 0));
    for (const Vertex& v : eyeball.vertices) t.offsets.push_back(r * (v.position - centre) + centre - v.position);
    targets.push_back(std::move(t));
  }
  return targets;
}

std::vector<float> morphWeights(const std::vector<MorphTarget>& targets, const FapValues& values) {
  std::vector<float> w(targets.size(), 0.0f);
  for (size_t i = 0; i < targets.size(); ++i)
    if (const auto& d = targets[i].drive; d && !targets[i].arkitArc)
      w[i] = std::pow(values[size_t(d->fap - 1)] * d->scale, float(d->power));
  return w;
}

}  // namespace facestyler
