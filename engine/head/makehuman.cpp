// Derives the generic head from the MakeHuman base mesh: cuts head and neck
// from the body, welds UV seams, finds each FDP from the geometry (eyelid and
// lip-line seams, the midline profile, the ears' extent) and labels regions.
// Every rule is geometric, so the result is reproducible from the package.
#include "core/error.h"
#include "head/generic_head.h"
#include "head/eye_texture.h"
#include "head/bust.h"
#include "head/eyelid_contour.h"
#include "head/internal/head_regions.h"
#include "mesh/mesh_import.h"
#include "mesh/mesh_ops.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace facestyler {
namespace {

struct Loop {
  std::vector<glm::vec3> points;
  Bounds bounds;
};

std::vector<Loop> seamLoops(const TriangleMesh& unwelded) {
  std::vector<Loop> loops;
  for (const auto& indices : boundaryLoops(unwelded)) {
    Loop l;
    for (uint32_t i : indices) {
      l.points.push_back(unwelded.vertices[i].position);
      l.bounds.add(unwelded.vertices[i].position);
    }
    loops.push_back(std::move(l));
  }
  return loops;
}

class Locator {
public:
  explicit Locator(const TriangleMesh& skin) : skin_(skin) {}

  // The skin vertex nearest to `target` in (x, y) among front-facing vertices
  // (normal.z > minNormalZ) in front of `minZ`.
  int32_t nearestFront(glm::vec2 target, float minZ, float minNormalZ = 0.0f) const {
    return best([&](const Vertex& v) {
      if (v.position.z < minZ || v.normal.z < minNormalZ) return kInf;
      return glm::length(glm::vec2(v.position) - target);
    });
  }
  int32_t nearest(const glm::vec3& target) const {
    return best([&](const Vertex& v) { return glm::length(v.position - target); });
  }
  // The vertex minimising `score` (kInf = excluded).
  template <typename F>
  int32_t best(F score) const {
    int32_t index = -1;
    float lowest = kInf;
    for (size_t i = 0; i < skin_.vertices.size(); ++i) {
      const float s = score(skin_.vertices[i]);
      if (s < lowest) {
        lowest = s;
        index = int32_t(i);
      }
    }
    if (index < 0) throw Error(ErrorKind::InvalidInput, "generic head: a feature point rule matched no vertex");
    return index;
  }
  const glm::vec3& pos(int32_t i) const { return skin_.vertices[size_t(i)].position; }

  static constexpr float kInf = std::numeric_limits<float>::infinity();

private:
  const TriangleMesh& skin_;
};

glm::vec3 extreme(const std::vector<glm::vec3>& pts, int axis, bool maximum) {
  return *std::max_element(pts.begin(), pts.end(), [&](const glm::vec3& a, const glm::vec3& b) {
    return maximum ? a[axis] < b[axis] : a[axis] > b[axis];
  });
}

// Loop point nearest to x = targetX on the upper (or lower) side of `centerY`.
glm::vec3 loopPointAt(const std::vector<glm::vec3>& pts, float targetX, float centerY, bool upper) {
  glm::vec3 bestPoint = pts.front();
  float bestD = Locator::kInf;
  for (const glm::vec3& p : pts) {
    if (upper ? p.y < centerY : p.y > centerY) continue;
    const float d = std::abs(p.x - targetX);
    if (d < bestD) {
      bestD = d;
      bestPoint = p;
    }
  }
  return bestPoint;
}

// What the derivation works on: the head being built, the seam loops of the
// cut (eyelid margins, the lip line) and the landmarks found so far.
struct Derivation {
  const std::filesystem::path& path;
  GenericHead head;
  std::vector<Loop> seams;
  const Loop* mouth = nullptr;  // the lip-line seam, one of `seams`
  float eyeY = 0.0f;
};

// The body and the eye mesh of the MakeHuman file.
std::pair<const ImportedMesh*, const ImportedMesh*> bodyAndEyes(const std::vector<ImportedMesh>& meshes,
                                                                const std::filesystem::path& path) {
  const ImportedMesh* body = nullptr;
  const ImportedMesh* eyes = nullptr;
  for (const ImportedMesh& m : meshes) {
    std::string lower = m.name;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (lower.find("eye") != std::string::npos) eyes = &m;
    else if (!body || m.mesh.vertices.size() > body->mesh.vertices.size())
      body = &m;
  }
  if (!body || !eyes) throwFileError(ErrorKind::Format, path.string(), "expected a body mesh and an eye mesh");
  return {body, eyes};
}

// Eyes: the eye mesh split by side, mapped as eyeballs, textured.
void buildEyes(Derivation& d, const ImportedMesh& eyes) {
  GenericHead& head = d.head;
  head.leftEye = extractTriangles(eyes.mesh, [](const Vertex& v) { return v.position.x > 0.0f; });
  head.rightEye = extractTriangles(eyes.mesh, [](const Vertex& v) { return v.position.x < 0.0f; });
  if (head.leftEye.vertices.empty() || head.rightEye.vertices.empty())
    throwFileError(ErrorKind::Format, d.path.string(), "eye mesh does not have a left and a right eye");
  head.leftEyeCenter = boundsOf(head.leftEye).center();
  head.rightEyeCenter = boundsOf(head.rightEye).center();
  mapEyeball(head.leftEye, head.leftEyeCenter);
  mapEyeball(head.rightEye, head.rightEyeCenter);
  if (!eyes.diffuseTexture) throwFileError(ErrorKind::Format, d.path.string(), "the eye mesh has no texture");
  head.eyeTexture = eyeballFromMakeHuman(*eyes.diffuseTexture);
  d.eyeY = 0.5f * (head.leftEyeCenter.y + head.rightEyeCenter.y);
}

// Head and neck: everything above a neck cut well below the chin, nothing of
// the shoulders, welded, the lips kept apart, the neck ending in a level ring,
// wound outwards.
void cutHeadAndNeck(Derivation& d, const ImportedMesh& body) {
  GenericHead& head = d.head;
  const float cutY = d.eyeY - kNeckCutBelowEyes;
  auto inHead = [&](const Vertex& v) { return v.position.y > cutY && std::abs(v.position.x) < kHeadCutHalfWidth; };
  d.seams = seamLoops(extractTriangles(body.mesh, inHead));
  // The lip line: a seam loop across the mouth, thin in height (the base
  // mesh's mouth is a slit whose two sides coincide). Its two sides are kept
  // apart, so the jaw opens the mouth onto its interior.
  for (const Loop& l : d.seams) {
    const glm::vec3 lc = l.bounds.center();
    if (std::abs(lc.x) < 0.005f && lc.y < d.eyeY - 0.04f && lc.y > d.eyeY - 0.1f &&
        l.bounds.max.z > head.leftEyeCenter.z && l.bounds.size().x > 0.02f &&
        (!d.mouth || l.bounds.size().y < d.mouth->bounds.size().y))
      d.mouth = &l;
  }
  if (!d.mouth) throwFileError(ErrorKind::Format, d.path.string(), "no lip-line seam found");
  TriangleMesh welded = weldVertices(body.mesh, 1e-5f, nullptr, d.mouth->points);
  head.skin = extractTriangles(welded, inHead);
  head.bust = cutBust(welded, cutY, kBustDepth, kBustHalfWidth);
  // The inside of the mouth (a closed bag behind the lips, now apart from
  // them) goes: the mouth interior (mouth.h) takes its place.
  keepLargestComponent(head.skin);
  head.skin = extractTriangles(head.skin, [](const Vertex&) { return true; });  // compact the vertices
  // A clean neck: the cut follows the triangles (a jagged edge); its boundary
  // vertices go down to its lowest point, so the neck ends in one level ring.
  {
    const auto loops = boundaryLoops(head.skin);
    const std::vector<uint32_t>* neck = nullptr;
    float lowest = 1e30f;
    for (const auto& loop : loops)
      for (uint32_t v : loop)
        if (head.skin.vertices[v].position.y < lowest) {
          lowest = head.skin.vertices[v].position.y;
          neck = &loop;
        }
    if (neck)
      for (uint32_t v : *neck) head.skin.vertices[v].position.y = lowest;
  }
  computeNormals(head.skin);
  if (head.skin.triangleCount() > 10000)
    throwFileError(ErrorKind::Limit, d.path.string(), "head has more than 10,000 triangles");
  // Outward winding: the nose tip's normal must point forward.
  const int32_t probe = Locator(head.skin).best([](const Vertex& v) { return -v.position.z; });
  if (head.skin.vertices[size_t(probe)].normal.z < 0.0f) {
    for (size_t t = 0; t + 2 < head.skin.indices.size(); t += 3)
      std::swap(head.skin.indices[t + 1], head.skin.indices[t + 2]);
    computeNormals(head.skin);
  }
}

// Open the eyes: the base mesh closes each opening with a skin surface in
// front of the eyeball; drop the triangles inside the lid margins, in front
// of the eyeball's centre, so the eyeballs show and can turn.
void openEyes(GenericHead& head) {
  for (int side = 0; side < 2; ++side) {
    auto P2 = [&](FdpId id) { return glm::vec2(head.point(side == 0 ? id : mirrorFdp(id))); };
    const EyeOpening opening(P2({3, 7}), P2({3, 1}), P2({3, 11}), P2({3, 3}));
    const float centerZ = side == 0 ? head.leftEyeCenter.z : head.rightEyeCenter.z;
    std::vector<uint32_t> kept;
    for (size_t t = 0; t + 2 < head.skin.indices.size(); t += 3) {
      const glm::vec3 m =
          (head.skin.vertices[head.skin.indices[t]].position + head.skin.vertices[head.skin.indices[t + 1]].position +
           head.skin.vertices[head.skin.indices[t + 2]].position) /
          3.0f;
      if (opening.contains(glm::vec2(m), 0.0003f) && m.z > centerZ) continue;
      kept.insert(kept.end(), head.skin.indices.begin() + long(t), head.skin.indices.begin() + long(t) + 3);
    }
    head.skin.indices = std::move(kept);
  }
}

// Places the FDPs on the cut head by geometric rules, group by group; each
// step may use the points of the steps before it.
class FdpRules {
public:
  explicit FdpRules(Derivation& d)
      : d_(d),
        head_(d.head),
        at_(d.head.skin),
        eyeY_(d.eyeY),
        eyeZ_(d.head.leftEyeCenter.z),
        mouthY_(d.mouth->bounds.center().y),
        m83_(extreme(d.mouth->points, 0, true)),
        m84_(extreme(d.mouth->points, 0, false)) {}

  void eyes();
  void midlineAndLips();
  void nose();
  void browsAndCheeks();
  void ears();
  void jawAndSkull();
  void inside();

private:
  void set(FdpId id, const glm::vec3& p, int32_t vertex) {
    head_.fdp[fdpIndex(id)] = p;
    head_.fdpVertex[fdpIndex(id)] = vertex;
  }
  void setVertex(FdpId id, int32_t vertex) { set(id, at_.pos(vertex), vertex); }
  void setMirrored(FdpId left, glm::vec2 targetLeft, float minZ, float minNormalZ = 0.0f) {
    setVertex(left, at_.nearestFront(targetLeft, minZ, minNormalZ));
    setVertex(mirrorFdp(left), at_.nearestFront({-targetLeft.x, targetLeft.y}, minZ, minNormalZ));
  }
  // Front-facing vertices on the midline (x = 0) between two heights: the most forward, or the deepest.
  int32_t midline(float yLo, float yHi, bool maxZ) const {
    return at_.best([&](const Vertex& v) {
      if (std::abs(v.position.x) > 0.002f || v.position.y < yLo || v.position.y > yHi || v.normal.z < -0.2f)
        return Locator::kInf;
      return maxZ ? -v.position.z : v.position.z;
    });
  }
  glm::vec3 P(FdpId id) const { return head_.point(id); }

  Derivation& d_;
  GenericHead& head_;
  Locator at_;
  const float eyeY_, eyeZ_, mouthY_;
  const glm::vec3 m83_, m84_;  // the lip line's corners
};

// Eyes (group 3) from the eyelid-margin seams around each eyeball.
void FdpRules::eyes() {
  for (int side = 0; side < 2; ++side) {
    const glm::vec3 c = side == 0 ? head_.leftEyeCenter : head_.rightEyeCenter;
    const Loop* lid = nullptr;
    for (const Loop& l : d_.seams) {
      const glm::vec3 lc = l.bounds.center();
      if (std::abs(lc.x - c.x) < 0.02f && std::abs(lc.y - c.y) < 0.02f && l.bounds.size().x > 0.01f) lid = &l;
    }
    if (!lid) throwFileError(ErrorKind::Format, d_.path.string(), "no eyelid seam found");
    const bool left = side == 0;
    const glm::vec3 outer = extreme(lid->points, 0, left);
    const glm::vec3 inner = extreme(lid->points, 0, !left);
    const float midX = 0.5f * (outer.x + inner.x);
    const float midY = lid->bounds.center().y;
    const glm::vec3 upper = loopPointAt(lid->points, midX, midY, true);
    const glm::vec3 lower = loopPointAt(lid->points, midX, midY, false);
    const TriangleMesh& eye = left ? head_.leftEye : head_.rightEye;
    const glm::vec3 pupil =
        std::max_element(eye.vertices.begin(), eye.vertices.end(), [](const Vertex& a, const Vertex& b) {
          return a.position.z < b.position.z;
        })->position;
    const float opening = upper.y - lower.y;
    auto id = [&](FdpId l) { return left ? l : mirrorFdp(l); };
    set(id({3, 7}), outer, at_.nearest(outer));
    set(id({3, 11}), inner, at_.nearest(inner));
    set(id({3, 1}), upper, at_.nearest(upper));
    set(id({3, 3}), lower, at_.nearest(lower));
    set(id({3, 5}), pupil, kOffSurface);
    setVertex(id({3, 13}), at_.nearestFront({midX, upper.y + std::max(opening, 0.004f) * 0.8f}, eyeZ_ - 0.02f, 0.2f));
    setVertex(id({3, 9}), at_.nearestFront({midX, lower.y - std::max(opening, 0.004f) * 0.8f}, eyeZ_ - 0.02f, 0.2f));
  }
}

// The midline profile (nose tip, subnasale, lips, chin) and the lips (groups 2
// and 8) from the lip line.
void FdpRules::midlineAndLips() {
  const Loop& mouth = *d_.mouth;
  const int32_t noseTip = midline(mouthY_ + 0.01f, eyeY_, true);
  setVertex({9, 3}, noseTip);
  const glm::vec3 p93 = at_.pos(noseTip);
  const int32_t upperLip = midline(mouthY_ + 0.002f, mouthY_ + 0.02f, true);
  setVertex({8, 1}, upperLip);
  setVertex({9, 15}, midline(at_.pos(upperLip).y, p93.y, false));  // subnasale: deepest point below the tip
  const int32_t lowerLip = midline(mouthY_ - 0.02f, mouthY_ - 0.002f, true);
  setVertex({8, 2}, lowerLip);
  const glm::vec3 p81 = P({8, 1}), p82 = P({8, 2});
  setVertex({2, 10}, midline(mouthY_ - 0.075f, p82.y - 0.015f, true));  // chin boss
  const glm::vec3 p210 = P({2, 10});
  setVertex({2, 1}, at_.best([&](const Vertex& v) {  // lowest midline point of the chin
    if (std::abs(v.position.x) > 0.002f || v.position.z < p210.z - 0.02f || v.position.y > p210.y) return Locator::kInf;
    return v.position.y;
  }));

  set({8, 3}, m83_, at_.nearest(m83_));
  set({8, 4}, m84_, at_.nearest(m84_));
  const glm::vec3 inner24 = loopPointAt(mouth.points, m83_.x * 0.85f, mouthY_, true);
  const glm::vec3 inner25 = loopPointAt(mouth.points, m84_.x * 0.85f, mouthY_, true);
  set({2, 4}, inner24, at_.nearest(inner24));
  set({2, 5}, inner25, at_.nearest(inner25));
  const glm::vec3 p22 = loopPointAt(mouth.points, 0.0f, mouthY_, true);
  const glm::vec3 p23 = loopPointAt(mouth.points, 0.0f, mouthY_, false);
  set({2, 2}, p22, at_.nearest(p22));
  set({2, 3}, p23, at_.nearest(p23));
  for (int s = 0; s < 2; ++s) {
    const float cx = (s == 0 ? inner24.x : inner25.x) * 0.5f;
    const glm::vec3 up = loopPointAt(mouth.points, cx, mouthY_, true);
    const glm::vec3 lo = loopPointAt(mouth.points, cx, mouthY_, false);
    set(s == 0 ? FdpId{2, 6} : FdpId{2, 7}, up, at_.nearest(up));
    set(s == 0 ? FdpId{2, 8} : FdpId{2, 9}, lo, at_.nearest(lo));
  }
  const float lipZ = std::min(p81.z, p82.z) - 0.02f;
  setMirrored({8, 5}, {m83_.x * 0.5f, mouthY_ + (p81.y - mouthY_) * 0.8f}, lipZ, 0.3f);
  setMirrored({8, 7}, {m83_.x * 0.5f, mouthY_ + (p82.y - mouthY_) * 0.8f}, lipZ, 0.3f);
  setMirrored({8, 10}, {m83_.x * 0.25f, p81.y + 0.001f}, lipZ, 0.3f);
  // Chin corners.
  setMirrored({2, 11}, {(P({8, 7}).x + m83_.x) * 0.5f, p210.y}, p210.z - 0.03f, 0.2f);
}

// The nose (group 9) beside the midline.
void FdpRules::nose() {
  const glm::vec3 p93 = P({9, 3}), p915 = P({9, 15}), p311 = P({3, 11});
  // The alar crease: along the horizontal profile at the wings' height, the
  // first local minimum of z outwards from the midline.
  const float wingY = p915.y + 0.3f * (p93.y - p915.y);
  float creaseX = 0.015f;
  float previousZ = Locator::kInf;
  for (float x = 0.004f; x < 0.04f; x += 0.001f) {
    const float z = at_.pos(at_.nearestFront({x, wingY}, p915.z - 0.03f)).z;
    if (z > previousZ + 1e-4f && x > 0.008f) {
      creaseX = x - 0.001f;
      break;
    }
    previousZ = std::min(previousZ, z);
  }
  setMirrored({9, 1}, {creaseX, wingY}, p915.z - 0.03f);
  setMirrored({9, 5}, {creaseX * 0.6f, p915.y + 0.002f}, p915.z - 0.02f);
  setMirrored({9, 7}, {p311.x * 0.55f, eyeY_ - 0.004f}, eyeZ_ - 0.01f, 0.1f);
  const float bumpY = 0.5f * (P({9, 6}).y + p93.y);
  setVertex({9, 12}, midline(bumpY - 0.004f, bumpY + 0.004f, true));
  setMirrored({9, 13}, {P({9, 7}).x * 0.7f, bumpY}, eyeZ_ - 0.01f, 0.1f);
}

// Eyebrows (group 4), cheeks (group 5).
void FdpRules::browsAndCheeks() {
  const glm::vec3 p37 = P({3, 7}), p311 = P({3, 11});
  setMirrored({4, 1}, {p311.x, eyeY_ + 0.017f}, eyeZ_ - 0.02f, 0.2f);
  setMirrored({4, 5}, {p37.x + 0.004f, eyeY_ + 0.013f}, eyeZ_ - 0.04f, 0.0f);
  setMirrored({4, 3}, {0.5f * (P({4, 1}).x + P({4, 5}).x), eyeY_ + 0.022f}, eyeZ_ - 0.03f, 0.2f);
  setMirrored({5, 1}, {m83_.x + 0.03f, m83_.y}, eyeZ_ - 0.06f, 0.2f);
  setMirrored({5, 3}, {0.5f * (P({3, 5}).x + p37.x), 0.5f * (P({9, 15}).y + P({9, 12}).y)}, eyeZ_ - 0.05f, 0.2f);
}

// Ears (group 10): the parts of the head that stand out sideways.
void FdpRules::ears() {
  const float yLo = P({9, 15}).y - 0.03f, yHi = eyeY_ + 0.03f;
  float skullHalfWidth = 0.0f;  // widest point of the skull above the ears
  for (const Vertex& v : head_.skin.vertices)
    if (v.position.y > eyeY_ + 0.04f && v.position.y < eyeY_ + 0.06f)
      skullHalfWidth = std::max(skullHalfWidth, std::abs(v.position.x));
  for (int s = 0; s < 2; ++s) {
    const float sign = s == 0 ? 1.0f : -1.0f;
    auto isEar = [&](const Vertex& v) {
      return sign * v.position.x > skullHalfWidth * 1.06f && v.position.y > yLo && v.position.y < yHi &&
             v.position.z < eyeZ_ - 0.06f;
    };
    auto pick = [&](auto score) {
      return at_.best([&](const Vertex& v) { return isEar(v) ? score(v) : Locator::kInf; });
    };
    const int32_t top = pick([](const Vertex& v) { return -v.position.y; });
    const int32_t bottom = pick([](const Vertex& v) { return v.position.y; });
    const float midEarY = 0.5f * (at_.pos(top).y + at_.pos(bottom).y);
    const int32_t back = pick([&](const Vertex& v) { return v.position.z + 4.0f * std::abs(v.position.y - midEarY); });
    const int32_t frontTop = pick(
        [&](const Vertex& v) { return -v.position.z + 2.0f * std::abs(v.position.y - (at_.pos(top).y - 0.012f)); });
    const int32_t frontBottom = pick(
        [&](const Vertex& v) { return -v.position.z + 2.0f * std::abs(v.position.y - (at_.pos(bottom).y + 0.008f)); });
    auto id = [&](int leftIndex) { return s == 0 ? FdpId{10, uint8_t(leftIndex)} : FdpId{10, uint8_t(leftIndex + 1)}; };
    setVertex(id(1), top);
    setVertex(id(5), bottom);
    setVertex(id(3), back);
    setVertex(id(9), frontTop);
    setVertex(id(7), frontBottom);
  }
}

// Jaw corners (the outermost point of the lower face below the ear lobe) and
// the skull (group 11).
void FdpRules::jawAndSkull() {
  const glm::vec3 p105 = P({10, 5});
  for (int s = 0; s < 2; ++s) {
    const float sign = s == 0 ? 1.0f : -1.0f;
    const float y = p105.y - 0.03f;
    setVertex(s == 0 ? FdpId{2, 13} : FdpId{2, 14}, at_.best([&](const Vertex& v) {
      if (std::abs(v.position.y - y) > 0.004f || v.position.z < p105.z - 0.005f || v.position.z > p105.z + 0.03f)
        return Locator::kInf;
      return -sign * v.position.x;
    }));
  }
  setVertex({11, 4},
            at_.best([](const Vertex& v) { return std::abs(v.position.x) > 0.003f ? Locator::kInf : -v.position.y; }));
  const glm::vec3 p114 = P({11, 4});
  set({11, 5}, p114 + glm::vec3(0.0f, 0.012f, 0.0f), kOffSurface);
  setVertex({11, 6}, at_.best([&](const Vertex& v) {
    if (std::abs(v.position.x) > 0.003f || std::abs(v.position.y - P({3, 5}).y) > 0.006f) return Locator::kInf;
    return v.position.z;
  }));
  const float hairlineY = eyeY_ + 0.56f * (p114.y - eyeY_);
  setVertex({11, 1}, midline(hairlineY - 0.004f, hairlineY + 0.004f, true));
  setMirrored({11, 3}, {P({4, 5}).x + 0.006f, hairlineY - 0.012f}, eyeZ_ - 0.05f, 0.1f);
}

// Inside the head: top of spine, teeth, tongue (off-surface, derived).
void FdpRules::inside() {
  const glm::vec3 p105 = P({10, 5}), p103 = P({10, 3}), p22 = P({2, 2}), p23 = P({2, 3});
  set({7, 1}, glm::vec3(0.0f, p105.y - 0.005f, p103.z + 0.025f), kOffSurface);
  set({9, 8}, glm::vec3(0.0f, p22.y + 0.009f, p22.z - 0.007f), kOffSurface);
  set({9, 10}, glm::vec3(0.0f, p22.y - 0.0005f, p22.z - 0.006f), kOffSurface);
  set({9, 11}, glm::vec3(0.0f, p23.y - 0.0015f, p23.z - 0.007f), kOffSurface);
  set({9, 9}, glm::vec3(0.0f, p23.y - 0.011f, p23.z - 0.009f), kOffSurface);
  set({6, 1}, glm::vec3(0.0f, p23.y - 0.004f, p23.z - 0.014f), kOffSurface);
  set({6, 2}, glm::vec3(0.0f, p23.y - 0.006f, p23.z - 0.04f), kOffSurface);
  set({6, 3}, glm::vec3(0.016f, p23.y - 0.006f, p23.z - 0.04f), kOffSurface);
  set({6, 4}, glm::vec3(-0.016f, p23.y - 0.006f, p23.z - 0.04f), kOffSurface);
}

}  // namespace

GenericBody loadMakeHumanBody(const std::filesystem::path& path) {
  const std::vector<ImportedMesh> meshes = importMeshes(path);
  const auto [body, eyes] = bodyAndEyes(meshes, path);
  const Bounds eyeBounds = boundsOf(eyes->mesh);
  const float cutY = eyeBounds.center().y - kNeckCutBelowEyes;
  GenericBody out;
  out.cutY = cutY;
  const TriangleMesh welded = weldVertices(body->mesh, 1e-5f);
  auto inHead = [&](const glm::vec3& p) { return p.y > cutY && std::abs(p.x) < kHeadCutHalfWidth; };
  auto inBust = [&](const glm::vec3& p) {
    return p.y < cutY && p.y > cutY - kBustDepth && std::abs(p.x) < kBustHalfWidth;
  };
  // The triangles of neither the head nor the bust: those with no vertex in
  // the head and one at least outside the bust, so they meet the bust's cut.
  TriangleMesh rest;
  rest.vertices = welded.vertices;
  for (size_t t = 0; t + 2 < welded.indices.size(); t += 3) {
    bool head = false, bust = true;
    for (size_t k = 0; k < 3; ++k) {
      const glm::vec3& p = welded.vertices[welded.indices[t + k]].position;
      head = head || inHead(p);
      bust = bust && inBust(p);
    }
    if (!head && !bust)
      rest.indices.insert(rest.indices.end(), welded.indices.begin() + long(t), welded.indices.begin() + long(t + 3));
  }
  out.body = extractTriangles(rest, [](const Vertex&) { return true; });  // compact
  computeNormals(out.body);
  out.height = boundsOf(welded).max.y;
  if (out.body.vertices.empty()) throwFileError(ErrorKind::Format, path.string(), "no body below the bust");
  return out;
}

GenericHead loadMakeHumanHead(const std::filesystem::path& path) {
  const std::vector<ImportedMesh> meshes = importMeshes(path);
  const auto [body, eyes] = bodyAndEyes(meshes, path);
  Derivation d{path, {}, {}, nullptr, 0.0f};
  buildEyes(d, *eyes);
  cutHeadAndNeck(d, *body);
  {
    FdpRules rules(d);
    rules.eyes();
    openEyes(d.head);  // (the rules find vertices; triangles are what the eyes' opening removes)
    rules.midlineAndLips();
    rules.nose();
    rules.browsAndCheeks();
    rules.ears();
    rules.jawAndSkull();
    rules.inside();
  }
  d.head.region = labelRegions(d.head);
  return std::move(d.head);
}

}  // namespace facestyler
