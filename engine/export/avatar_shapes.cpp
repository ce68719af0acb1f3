#include "export/avatar_shapes.h"

#include "core/atomic_file.h"
#include "core/error.h"

#include <dlib/optimization/optimization_solve_qp_using_smo.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <sstream>
#include <utility>

namespace facestyler {
namespace {

using Values = std::initializer_list<std::pair<int, float>>;

AvatarShape shape(std::string name, Values values) {
  AvatarShape s;
  s.name = std::move(name);
  for (const auto& [fap, value] : values) s.faps[size_t(fap - 1)] = value;
  return s;
}

AvatarShape look(std::string name, float leftYaw, float leftPitch, float rightYaw, float rightPitch) {
  AvatarShape s;
  s.name = std::move(name);
  s.leftYaw = leftYaw, s.leftPitch = leftPitch, s.rightYaw = rightYaw, s.rightPitch = rightPitch;
  return s;
}

// A shape and its mirror: the person's left FAPs swapped for the right ones.
// Pairs (l, r): (6,7) (8,9) (10,11) (12,13) (19,20) (21,22) (31,32) (33,34)
// (35,36) (37,38) (39,40) (41,42) (53,54) (55,56) (57,58) (59,60) (61,62).
int mirrorFap(int f) {
  static constexpr std::pair<int, int> kPairs[] = {{6, 7},   {8, 9},   {10, 11}, {12, 13}, {19, 20}, {21, 22},
                                                   {31, 32}, {33, 34}, {35, 36}, {37, 38}, {39, 40}, {41, 42},
                                                   {53, 54}, {55, 56}, {57, 58}, {59, 60}, {61, 62}};
  for (const auto& [l, r] : kPairs) {
    if (f == l) return r;
    if (f == r) return l;
  }
  return f;
}

AvatarShape mirrored(const AvatarShape& left, std::string name) {
  AvatarShape s;
  s.name = std::move(name);
  for (int f = 1; f <= int(kFapCount); ++f) s.faps[size_t(mirrorFap(f) - 1)] = left.faps[size_t(f - 1)];
  if (left.faps[14] != 0) s.faps[14] = -left.faps[14];  // shift_jaw: a signed sideways motion
  return s;
}

std::vector<AvatarShape> buildShapes() {
  constexpr float E = kArkitEyeLook;
  std::vector<AvatarShape> s;
  auto pair = [&](const std::string& stem, Values leftValues) {
    s.push_back(shape(stem + "Left", leftValues));
    s.push_back(mirrored(s.back(), stem + "Right"));
  };
  // Eyes, left then right, in Apple's order.
  const AvatarShape blinkL = shape("eyeBlinkLeft", {{19, 1024}});
  const AvatarShape squintL = shape("eyeSquintLeft", {{21, 400}});
  const AvatarShape wideL = shape("eyeWideLeft", {{19, -300}, {21, -100}});
  s.push_back(blinkL);
  s.push_back(look("eyeLookDownLeft", 0, E, 0, 0));
  s.push_back(look("eyeLookInLeft", -E, 0, 0, 0));
  s.push_back(look("eyeLookOutLeft", E, 0, 0, 0));
  s.push_back(look("eyeLookUpLeft", 0, -E, 0, 0));
  s.push_back(squintL);
  s.push_back(wideL);
  s.push_back(mirrored(blinkL, "eyeBlinkRight"));
  s.push_back(look("eyeLookDownRight", 0, 0, 0, E));
  s.push_back(look("eyeLookInRight", 0, 0, E, 0));
  s.push_back(look("eyeLookOutRight", 0, 0, -E, 0));
  s.push_back(look("eyeLookUpRight", 0, 0, 0, -E));
  s.push_back(mirrored(squintL, "eyeSquintRight"));
  s.push_back(mirrored(wideL, "eyeWideRight"));
  // Jaw.
  s.push_back(shape("jawForward", {{14, 300}}));
  s.push_back(shape("jawLeft", {{15, -400}}));
  s.push_back(shape("jawRight", {{15, 400}}));
  s.push_back(shape("jawOpen", {{3, 1024}}));
  // Mouth.
  s.push_back(shape("mouthClose", {{4, 300},
                                   {8, 300},
                                   {9, 300},
                                   {51, 300},
                                   {55, 300},
                                   {56, 300},
                                   {5, 300},
                                   {10, 300},
                                   {11, 300},
                                   {52, 300},
                                   {57, 300},
                                   {58, 300}}));
  s.push_back(shape("mouthFunnel", {{16, 200},
                                    {17, 200},
                                    {6, -100},
                                    {7, -100},
                                    {53, -100},
                                    {54, -100},
                                    {4, -150},
                                    {51, -150},
                                    {5, -200},
                                    {52, -200}}));
  s.push_back(shape("mouthPucker", {{16, 300}, {17, 300}, {6, -250}, {7, -250}, {53, -250}, {54, -250}}));
  s.push_back(shape("mouthLeft", {{6, 150}, {53, 150}, {7, -150}, {54, -150}}));
  s.push_back(shape("mouthRight", {{6, -150}, {53, -150}, {7, 150}, {54, 150}}));
  pair("mouthSmile", {{12, 300}, {59, 300}, {6, 100}, {53, 100}});
  pair("mouthFrown", {{12, -400}, {59, -400}});
  pair("mouthDimple", {{6, 150}, {53, 150}});
  pair("mouthStretch", {{6, 120}, {53, 120}, {12, -150}, {59, -150}, {10, -150}, {57, -150}});
  s.push_back(shape("mouthRollLower", {{16, -150}, {52, 150}, {57, 150}, {58, 150}}));
  s.push_back(shape("mouthRollUpper", {{17, -150}, {51, 150}, {55, 150}, {56, 150}}));
  s.push_back(
      shape("mouthShrugLower", {{5, 200}, {10, 200}, {11, 200}, {52, 200}, {57, 200}, {58, 200}, {16, 50}, {18, 400}}));
  s.push_back(
      shape("mouthShrugUpper", {{4, -100}, {8, -100}, {9, -100}, {51, -150}, {55, -150}, {56, -150}, {17, 100}}));
  pair("mouthPress", {{8, 150}, {55, 150}, {10, 150}, {57, 150}, {4, 75}, {51, 75}, {5, 75}, {52, 75}});
  pair("mouthLowerDown", {{10, -900}, {57, -900}, {5, -450}, {52, -450}});
  pair("mouthUpperUp", {{8, -300}, {55, -300}, {4, -150}, {51, -150}});
  // Brows, cheeks, nose, tongue.
  pair("browDown", {{31, -150}, {33, -100}, {35, -50}, {37, 150}});
  s.push_back(shape("browInnerUp", {{31, 300}, {32, 300}, {33, 150}, {34, 150}}));
  pair("browOuterUp", {{35, 300}, {33, 300}});
  s.push_back(shape("cheekPuff", {{39, 300}, {40, 300}}));
  pair("cheekSquint", {{41, 300}});
  pair("noseSneer", {{61, 150}});
  s.push_back(shape("tongueOut", {{45, 400}}));
  // Apple's order between the pairs: the table above keeps it (mouthSmileLeft,
  // mouthSmileRight, mouthFrownLeft, ...).

  // Oculus visemes: sil, then MPEG-4's 14 in their order.
  s.push_back(shape("viseme_sil", {}));
  static constexpr const char* kOculus[] = {"PP", "FF", "TH", "DD", "kk", "CH", "SS",
                                            "nn", "RR", "aa", "E",  "I",  "O",  "U"};
  for (int v = 1; v <= 14; ++v) {
    AvatarShape o;
    o.name = std::string("viseme_") + kOculus[v - 1];
    o.faps = visemeFaps(v);
    s.push_back(o);
  }
  // The extras.
  s.push_back(shape("mouthOpen", {{3, 700}, {4, -100}, {51, -100}, {5, -150}, {52, -150}}));
  s.push_back(
      shape("mouthSmile", {{12, 300}, {59, 300}, {6, 100}, {53, 100}, {13, 300}, {60, 300}, {7, 100}, {54, 100}}));
  s.push_back(shape("eyesClosed", {{19, 1024}, {20, 1024}}));
  s.push_back(look("eyesLookUp", 0, -E, 0, -E));
  s.push_back(look("eyesLookDown", 0, E, 0, E));
  return s;
}

}  // namespace

MorphSet morphSetFromName(std::string_view name) {
  if (name == "mpeg4") return MorphSet::Mpeg4;
  if (name == "arkit") return MorphSet::Arkit;
  if (name == "all") return MorphSet::All;
  throw Error(ErrorKind::InvalidInput, "unknown morph set \"" + std::string(name) + "\" (mpeg4, arkit or all)");
}

const std::vector<AvatarShape>& avatarShapes() {
  static const std::vector<AvatarShape> shapes = buildShapes();
  return shapes;
}

ArkitFit::ArkitFit(const GenericHead& head, const AnimationRig& rig) : head_(head), rig_(rig) {
  for (const Vertex& v : head.skin.vertices) rest_.push_back(v.position);
  if (rig.mouth)
    for (const Vertex& v : rig.mouth->mesh.vertices) rest_.push_back(v.position);
  const std::vector<AvatarShape>& shapes = avatarShapes();
  // Each FAP's first-order motion a unit (a central difference: exact for the
  // translating FAPs, the tangent of the turning ones), and their Gram matrix.
  std::vector<std::vector<glm::vec3>> unit(kFapCount);
  for (size_t f = 0; f < kFapCount; ++f) {
    if (f >= 47 && f <= 49) continue;  // the head's turn: the joints'
    FapValues plus{}, minus{};
    plus[f] = kDifferenceStep, minus[f] = -kDifferenceStep;
    const std::vector<glm::vec3> a = engine(plus), b = engine(minus);
    bool moves = false;
    unit[f].resize(a.size());
    for (size_t v = 0; v < a.size(); ++v) {
      unit[f][v] = (a[v] - b[v]) / (2.0f * kDifferenceStep);
      moves = moves || unit[f][v] != glm::vec3(0.0f);
    }
    if (!moves) unit[f].clear();
  }
  gram_.assign(kFapCount * kFapCount, 0.0);
  for (size_t f = 0; f < kFapCount; ++f)
    for (size_t g = f; g < kFapCount && !unit[f].empty(); ++g) {
      if (unit[g].empty()) continue;
      double d = 0.0;
      for (size_t v = 0; v < rest_.size(); ++v) d += double(glm::dot(unit[f][v], unit[g][v]));
      gram_[f * kFapCount + g] = gram_[g * kFapCount + f] = d;
    }
  // The shapes' first-order motions' Gram matrix: S G S' (S: the shapes' FAPs).
  const size_t n = kArkitShapeCount;
  shapeGram_.assign(n * kFapCount, 0.0);  // S G, row-major
  for (size_t i = 0; i < n; ++i)
    for (size_t g = 0; g < kFapCount; ++g) {
      double d = 0.0;
      for (size_t f = 0; f < kFapCount; ++f) d += double(shapes[i].faps[f]) * gram_[f * kFapCount + g];
      shapeGram_[i * kFapCount + g] = d;
    }
  normal_.assign(n * n, 0.0);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      double d = 0.0;
      for (size_t g = 0; g < kFapCount; ++g) d += shapeGram_[i * kFapCount + g] * double(shapes[j].faps[g]);
      normal_[i * n + j] = d;
    }
}

std::vector<glm::vec3> ArkitFit::engine(const FapValues& values) const {
  // The face's own motion: the head's turn (FAPs 48-50) is the joints' (in a
  // glTF reader, Head or head_1..8), not a shape's.
  FapValues face = values;
  face[47] = face[48] = face[49] = 0.0f;
  std::vector<glm::vec3> out = deformSkin(head_, rig_, face);
  if (rig_.mouth) {
    const std::vector<glm::vec3> mouth = deformMouth(*rig_.mouth, rig_, face);
    out.insert(out.end(), mouth.begin(), mouth.end());
  }
  for (size_t v = 0; v < out.size(); ++v) out[v] -= rest_[v];
  return out;
}

std::vector<glm::vec3> ArkitFit::blend(const std::vector<float>& weights) const {
  // The shapes' offsets (52 deformations) only when asked for: the export needs none.
  std::call_once(offsetsOnce_, [&] {
    offsets_.resize(kArkitShapeCount);
    for (size_t i = 0; i < kArkitShapeCount; ++i) offsets_[i] = engine(avatarShapes()[i].faps);
  });
  std::vector<glm::vec3> out(rest_.size(), glm::vec3(0.0f));
  for (size_t i = 0; i < kArkitShapeCount && i < weights.size(); ++i)
    if (weights[i] != 0.0f)
      for (size_t v = 0; v < out.size(); ++v) out[v] += weights[i] * offsets_[i][v];
  return out;
}

std::vector<float> ArkitFit::weights(const FapValues& values, const std::vector<float>* from) const {
  const size_t n = kArkitShapeCount;
  const std::vector<AvatarShape>& shapes = avatarShapes();
  // The fit is made in the FAPs' first-order motions U (a vertex's motion a
  // unit of each FAP): min |U (S'w - x)|^2 over 0 <= w <= 1, S the shapes'
  // FAPs, x the frame's. The arcs' correctives (export/internal/head_morphs.h)
  // make the 52 at w move as the engine moves S'w, so a frame is matched where
  // its FAPs are, the jaw's and the lids' turns included, and the residual is
  // what the 52 cannot span. 0.5 w'Qw + b'w with Q = S G S', b = -S G x, G = U'U,
  // a small ridge keeping Q positive definite (the eyes' shapes move no skin).
  const long size = long(n);
  dlib::matrix<double> q(size, size);
  dlib::matrix<double, 0, 1> b(size), w(size), lower(size), upper(size);
  double trace = 0.0;
  for (size_t i = 0; i < n; ++i) trace += normal_[i * n + i];
  const double ridge = 1e-9 * trace / double(n) + 1e-18;
  for (size_t i = 0; i < n; ++i) {
    double bi = 0.0;
    for (size_t f = 0; f < kFapCount; ++f)
      if (f < 47 || f > 49) bi -= shapeGram_[i * kFapCount + f] * double(values[f]);
    b(long(i)) = bi;
    for (size_t j = 0; j < n; ++j) q(long(i), long(j)) = normal_[i * n + j] + (i == j ? ridge : 0.0);
    lower(long(i)) = 0.0;
    upper(long(i)) = shapes[i].turnsEyes() ? 0.0 : 1.0;
    w(long(i)) = from && from->size() == n ? std::clamp(double((*from)[i]), lower(long(i)), upper(long(i))) : 0.0;
  }
  // Stops at a KKT gap of 1e-6 of Q's trace: the fit's errors are the same to
  // 0.001 mm as at 1e-9 (measured over the xface files), at a tenth of the time.
  dlib::solve_qp_box_constrained(q, b, w, lower, upper, 1e-6 * (trace + 1e-30), 20000);
  std::vector<float> out(n);
  for (size_t i = 0; i < n; ++i) out[i] = float(std::clamp(w(long(i)), 0.0, 1.0));
  // The looks, from the eyeballs' FAPs.
  const float au = Fapu::AU;
  const float yawL = values[22] * au, yawR = values[23] * au, pitchL = values[24] * au, pitchR = values[25] * au;
  for (size_t i = 0; i < n; ++i) {
    const AvatarShape& s = shapes[i];
    if (!s.turnsEyes()) continue;
    float t = 0.0f;
    if (s.leftYaw != 0) t = yawL / s.leftYaw;
    if (s.leftPitch != 0) t = pitchL / s.leftPitch;
    if (s.rightYaw != 0) t = yawR / s.rightYaw;
    if (s.rightPitch != 0) t = pitchR / s.rightPitch;
    out[i] = std::clamp(t, 0.0f, 1.0f);
  }
  return out;
}

void writeArkitCurves(const std::filesystem::path& out, const FapStream& stream, const ArkitFit& fit) {
  const std::string ext = out.extension().string();
  if (ext != ".csv" && ext != ".json")
    throwFileError(ErrorKind::InvalidInput, out.string(), "the curves' file must end in .csv or .json");
  if (stream.frames.empty()) throw Error(ErrorKind::InvalidInput, "the FAP stream has no frames");
  const double fps = stream.fps > 0.0 ? stream.fps : 25.0;
  const std::vector<AvatarShape>& shapes = avatarShapes();
  std::vector<std::vector<float>> rows;
  FapValues state{};
  for (const FapFrame& f : stream.frames)
    rows.push_back(fit.weights(expandFrame(f, state), rows.empty() ? nullptr : &rows.back()));
  std::string text;
  if (ext == ".csv") {
    std::ostringstream s;
    s << "frame,time";
    for (size_t i = 0; i < kArkitShapeCount; ++i) s << ',' << shapes[i].name;
    s << '\n';
    char buf[32];
    for (size_t r = 0; r < rows.size(); ++r) {
      std::snprintf(buf, sizeof buf, "%zu,%.4f", r, double(r) / fps);
      s << buf;
      for (float w : rows[r]) {
        std::snprintf(buf, sizeof buf, ",%.4f", double(w));
        s << buf;
      }
      s << '\n';
    }
    text = s.str();
  } else {
    nlohmann::json doc;
    doc["fps"] = fps;
    doc["names"] = nlohmann::json::array();
    for (size_t i = 0; i < kArkitShapeCount; ++i) doc["names"].push_back(shapes[i].name);
    doc["frames"] = nlohmann::json::array();
    for (const auto& row : rows) {
      nlohmann::json r = nlohmann::json::array();
      for (float w : row) r.push_back(std::round(double(w) * 1e4) / 1e4);
      doc["frames"].push_back(std::move(r));
    }
    text = doc.dump() + "\n";
  }
  writeFileAtomically(out, text);
}

}  // namespace facestyler
