#include "export/avatar_body.h"

#include "core/error.h"
#include "mesh/mesh_ops.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <queue>
#include <unordered_map>

namespace facestyler {
namespace {

// Drillis and Contini's segment fractions of the standing height H.
constexpr float kHipJoint = 0.530f, kKnee = 0.285f, kAnkle = 0.039f;
constexpr float kElbowAlongArm = 0.42f, kWristAlongArm = 0.75f;

enum class Part { Trunk, LeftArm, RightArm, LeftLeg, RightLeg };

struct Skeleton {
  std::vector<BodyJoint> joints;
  std::vector<Part> part;  // per joint
  int add(const std::string& name, int parent, glm::vec3 at, Part p) {
    joints.push_back({name, parent, at});
    part.push_back(p);
    return int(joints.size() - 1);
  }
};

std::vector<std::vector<uint32_t>> adjacency(const TriangleMesh& m) {
  std::vector<std::vector<uint32_t>> adj(m.vertices.size());
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = m.indices[t + size_t(k)], b = m.indices[t + size_t((k + 1) % 3)];
      adj[a].push_back(b);
      adj[b].push_back(a);
    }
  for (auto& a : adj) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  return adj;
}

// The centroid of the vertices `keep` accepts; `fallback` when none does.
template <typename Keep>
glm::vec3 centroid(const TriangleMesh& m, Keep keep, glm::vec3 fallback) {
  glm::dvec3 sum(0.0);
  size_t n = 0;
  for (const Vertex& v : m.vertices)
    if (keep(v.position)) sum += glm::dvec3(v.position), ++n;
  return n ? glm::vec3(sum / double(n)) : fallback;
}

// Geodesic distances over the mesh's edges from `seeds`, within `inside`.
std::vector<float> geodesic(const TriangleMesh& m, const std::vector<std::vector<uint32_t>>& adj,
                            const std::vector<uint32_t>& seeds, const std::vector<bool>& inside) {
  std::vector<float> d(m.vertices.size(), INFINITY);
  using Item = std::pair<float, uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (uint32_t s : seeds) d[s] = 0.0f, open.push({0.0f, s});
  while (!open.empty()) {
    const auto [dist, v] = open.top();
    open.pop();
    if (dist > d[v]) continue;
    for (uint32_t n : adj[v]) {
      if (!inside[n]) continue;
      const float nd = dist + glm::length(m.vertices[n].position - m.vertices[v].position);
      if (nd < d[n]) d[n] = nd, open.push({nd, n});
    }
  }
  return d;
}

struct Arm {
  glm::vec3 shoulder, elbow, wrist;
  std::array<std::array<glm::vec3, 4>, 5> fingers{};  // thumb, index, middle, ring, pinky; base to tip
};

// One arm's joints from its vertices (`side` +1: the person's left).
Arm findArm(const TriangleMesh& m, const std::vector<std::vector<uint32_t>>& adj, float side) {
  std::vector<bool> inside(m.vertices.size());
  std::vector<uint32_t> seeds;
  for (size_t v = 0; v < m.vertices.size(); ++v) {
    const glm::vec3& p = m.vertices[v].position;
    inside[v] = side * p.x > kBustHalfWidth && p.y > 0.5f;
    if (inside[v] && side * p.x < kBustHalfWidth + 0.01f) seeds.push_back(uint32_t(v));
  }
  if (seeds.empty()) throw Error(ErrorKind::InvalidInput, "the generic body has no arm beside its bust");
  const std::vector<float> d = geodesic(m, adj, seeds, inside);
  float length = 0.0f;
  for (size_t v = 0; v < d.size(); ++v)
    if (std::isfinite(d[v])) length = std::max(length, d[v]);
  // The arm's middle at a geodesic distance: the centroid of a 1.5 cm band.
  auto at = [&](float dist) {
    glm::dvec3 sum(0.0);
    size_t n = 0;
    for (size_t v = 0; v < d.size(); ++v)
      if (std::isfinite(d[v]) && std::abs(d[v] - dist) < 0.0075f) sum += glm::dvec3(m.vertices[v].position), ++n;
    return n ? glm::vec3(sum / double(n)) : glm::vec3(0.0f);
  };
  Arm arm;
  arm.shoulder = at(0.01f);
  arm.shoulder.x -= side * 0.01f;  // the joint inside the shoulder's cap
  arm.elbow = at(kElbowAlongArm * length);
  arm.wrist = at(kWristAlongArm * length);
  // Fingertips: the farthest vertices, each at least 1.8 cm from the others.
  std::vector<uint32_t> order;
  for (size_t v = 0; v < d.size(); ++v)
    if (std::isfinite(d[v]) && d[v] > kWristAlongArm * length + 0.04f) order.push_back(uint32_t(v));
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return d[a] > d[b]; });
  std::vector<uint32_t> tips;
  for (uint32_t v : order) {
    if (tips.size() == 5) break;
    bool apart = true;
    for (uint32_t t : tips) apart = apart && glm::length(m.vertices[v].position - m.vertices[t].position) > 0.018f;
    if (apart) tips.push_back(v);
  }
  const glm::vec3 handAxis = glm::normalize(arm.wrist - arm.elbow);
  if (tips.size() < 5) {  // no five fingertips found: five chains straight down the hand
    for (size_t f = 0; f < 5; ++f)
      for (size_t k = 0; k < 4; ++k) arm.fingers[f][k] = arm.wrist + handAxis * (0.09f + 0.025f * float(k));
    return arm;
  }
  // The thumb reaches least far; then the fingers in order of nearness to it.
  std::sort(tips.begin(), tips.end(), [&](uint32_t a, uint32_t b) { return d[a] < d[b]; });
  std::vector<uint32_t> ordered = {tips[0]};
  std::vector<uint32_t> left(tips.begin() + 1, tips.end());
  while (!left.empty()) {
    const glm::vec3 last = m.vertices[ordered.back()].position;
    auto next = std::min_element(left.begin(), left.end(), [&](uint32_t a, uint32_t b) {
      return glm::length(m.vertices[a].position - last) < glm::length(m.vertices[b].position - last);
    });
    ordered.push_back(*next);
    left.erase(next);
  }
  // Each finger's joints back from its tip along the surface (steepest descent
  // of the distance), at the phalanges' lengths, moved to the finger's middle.
  static constexpr std::array<std::array<float, 3>, 5> kPhalanges = {{{0.030f, 0.060f, 0.095f},
                                                                      {0.022f, 0.047f, 0.090f},
                                                                      {0.024f, 0.052f, 0.097f},
                                                                      {0.023f, 0.049f, 0.092f},
                                                                      {0.020f, 0.040f, 0.080f}}};
  for (size_t f = 0; f < 5; ++f) {
    std::vector<uint32_t> path = {ordered[f]};
    while (d[path.back()] > 0.0f && path.size() < 400) {
      uint32_t best = path.back();
      for (uint32_t n : adj[path.back()])
        if (inside[n] && d[n] < d[best]) best = n;
      if (best == path.back()) break;
      path.push_back(best);
    }
    const float tipDistance = d[ordered[f]];
    auto middleAt = [&](float back) {
      uint32_t on = path.back();
      for (uint32_t v : path)
        if (tipDistance - d[v] >= back) {
          on = v;
          break;
        }
      const glm::vec3 p = m.vertices[on].position;
      glm::dvec3 sum(0.0);
      size_t n = 0;
      for (size_t v = 0; v < d.size(); ++v)
        if (std::isfinite(d[v]) && std::abs(d[v] - d[on]) < 0.004f && glm::length(m.vertices[v].position - p) < 0.012f)
          sum += glm::dvec3(m.vertices[v].position), ++n;
      return n ? glm::vec3(sum / double(n)) : p;
    };
    arm.fingers[f][3] = m.vertices[ordered[f]].position;
    for (size_t k = 0; k < 3; ++k) arm.fingers[f][2 - k] = middleAt(kPhalanges[f][k]);
  }
  return arm;
}

// The distance from p to the segment a-b.
float segmentDistance(glm::vec3 p, glm::vec3 a, glm::vec3 b) {
  const glm::vec3 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  const float t = len2 > 1e-12f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * ab));
}

Part partOf(glm::vec3 p, float crotchY) {
  if (std::abs(p.x) > kBustHalfWidth && p.y > 0.5f) return p.x > 0 ? Part::LeftArm : Part::RightArm;
  if (p.y < crotchY) return p.x > 0 ? Part::LeftLeg : Part::RightLeg;
  return Part::Trunk;
}

// Joint transforms of a pose (rotations per joint, about the joint) applied
// to rest positions: world matrices, parents before children.
std::vector<glm::mat4> worldPose(const Skeleton& s, const std::vector<glm::quat>& local) {
  std::vector<glm::mat4> world(s.joints.size());
  for (size_t j = 0; j < s.joints.size(); ++j) {
    const glm::vec3 at = s.joints[j].position;
    const glm::mat4 own =
        glm::translate(glm::mat4(1.0f), at) * glm::mat4_cast(local[j]) * glm::translate(glm::mat4(1.0f), -at);
    world[j] = s.joints[j].parent >= 0 ? world[size_t(s.joints[j].parent)] * own : own;
  }
  return world;
}

glm::vec3 srgbToLinear(const std::uint8_t* px) {
  auto lin = [](std::uint8_t c) {
    const float x = float(c) / 255.0f;
    return x <= 0.04045f ? x / 12.92f : std::pow((x + 0.055f) / 1.055f, 2.4f);
  };
  return {lin(px[0]), lin(px[1]), lin(px[2])};
}

// The per-channel median of a map's colours at the vertices `keep` accepts.
template <typename Keep>
glm::vec3 medianColour(const TriangleMesh& m, const Image8& map, Keep keep, glm::vec3 fallback) {
  std::array<std::vector<float>, 3> c;
  if (map.empty()) return fallback;
  for (const Vertex& v : m.vertices) {
    if (!keep(v.position)) continue;
    const int x = std::clamp(int(std::lround(v.uv.x * float(map.width - 1))), 0, map.width - 1);
    const int y = std::clamp(int(std::lround(v.uv.y * float(map.height - 1))), 0, map.height - 1);
    const glm::vec3 l = srgbToLinear(map.at(x, y));
    for (int k = 0; k < 3; ++k) c[size_t(k)].push_back(l[k]);
  }
  if (c[0].empty()) return fallback;
  glm::vec3 out;
  for (int k = 0; k < 3; ++k) {
    auto& v = c[size_t(k)];
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    out[k] = v[v.size() / 2];
  }
  return out;
}

}  // namespace

int AvatarBody::joint(const std::string& name) const {
  for (size_t j = 0; j < joints.size(); ++j)
    if (joints[j].name == name) return int(j);
  return -1;
}

namespace {

using Graph = std::vector<std::vector<uint32_t>>;

// The skeleton in the generic body's own pose: its joints by name and part,
// and each joint's segment (to its first child; the trunk's up the spine).
struct BodySkeleton {
  Skeleton s;
  int hips = -1, spine = -1, spine2 = -1, neck = -1, head = -1, leftEye = -1, rightEye = -1;
  std::map<std::string, int> armRoot;  // "Left"/"Right": the upper arm
  float hipY = 0.0f;
  glm::vec3 neckAt{0.0f};
  std::vector<int> childOf;  // a joint's segment's far end
  float crotchY() const { return hipY - 0.08f; }
};

glm::vec3 trunkAt(const TriangleMesh& body, float y) {
  const glm::vec3 c = centroid(
      body, [&](glm::vec3 p) { return std::abs(p.y - y) < 0.01f && std::abs(p.x) < 0.15f; }, glm::vec3(0, y, 0));
  return glm::vec3(0.0f, y, c.z);
}

// One side's arm: shoulder, upper arm, forearm, hand and five fingers of four joints.
void addArm(BodySkeleton& k, const TriangleMesh& body, const Graph& adj, float side) {
  static constexpr const char* kFingers[] = {"Thumb", "Index", "Middle", "Ring", "Pinky"};
  Skeleton& s = k.s;
  const std::string S = side > 0 ? "Left" : "Right";
  const Part P = side > 0 ? Part::LeftArm : Part::RightArm;
  const Arm arm = findArm(body, adj, side);
  const int shoulder =
      s.add(S + "Shoulder", k.spine2, glm::vec3(side * 0.03f, arm.shoulder.y + 0.03f, arm.shoulder.z), Part::Trunk);
  const int upper = s.add(S + "Arm", shoulder, arm.shoulder, P);
  const int fore = s.add(S + "ForeArm", upper, arm.elbow, P);
  const int hand = s.add(S + "Hand", fore, arm.wrist, P);
  for (size_t f = 0; f < 5; ++f) {
    int parent = hand;
    for (size_t j = 0; j < 4; ++j)
      parent = s.add(S + "Hand" + kFingers[f] + std::to_string(j + 1), parent, arm.fingers[f][j], P);
  }
  k.armRoot[S] = upper;
}

// One side's leg: hip, knee, ankle, the ball of the foot and the toes' end.
void addLeg(BodySkeleton& k, const GenericBody& generic, float side) {
  const TriangleMesh& body = generic.body;
  const float H = generic.height;
  Skeleton& s = k.s;
  const std::string S = side > 0 ? "Left" : "Right";
  const Part L = side > 0 ? Part::LeftLeg : Part::RightLeg;
  auto legAt = [&](float y) {
    return centroid(
        body, [&](glm::vec3 p) { return std::abs(p.y - y) < 0.01f && side * p.x > 0.02f && side * p.x < 0.3f; },
        glm::vec3(side * 0.09f, y, 0));
  };
  const glm::vec3 hipJoint(side * 0.09f, k.hipY - 0.03f, trunkAt(body, k.hipY - 0.03f).z);
  const int up = s.add(S + "UpLeg", k.hips, hipJoint, L);
  const int knee = s.add(S + "Leg", up, legAt(kKnee * H), L);
  const glm::vec3 ankle = legAt(kAnkle * H + 0.03f);
  const int foot = s.add(S + "Foot", knee, ankle, L);
  float front = ankle.z;
  for (const Vertex& v : body.vertices)
    if (side * v.position.x > 0.02f && v.position.y < 0.05f) front = std::max(front, v.position.z);
  const glm::vec3 ball = centroid(
      body,
      [&](glm::vec3 p) {
        return side * p.x > 0.02f && p.y < 0.06f && std::abs(p.z - (ankle.z + 0.7f * (front - ankle.z))) < 0.01f;
      },
      ankle + glm::vec3(0, -0.05f, 0.1f));
  const int toe = s.add(S + "ToeBase", foot, ball, L);
  s.add(S + "Toe_End", toe, glm::vec3(ball.x, ball.y, front), L);
}

BodySkeleton placeJoints(const GenericBody& generic, const Graph& adj, const AnimationRig& rig) {
  const TriangleMesh& body = generic.body;
  BodySkeleton k;
  Skeleton& s = k.s;
  k.hipY = kHipJoint * generic.height + 0.02f;
  const float hipY = k.hipY, neckY = generic.cutY - 0.04f;
  k.hips = s.add("Hips", -1, trunkAt(body, hipY), Part::Trunk);
  k.spine = s.add("Spine", k.hips, trunkAt(body, hipY + 0.10f * (neckY - hipY) / 0.5f), Part::Trunk);
  const int spine1 = s.add("Spine1", k.spine, trunkAt(body, hipY + 0.21f * (neckY - hipY) / 0.5f), Part::Trunk);
  k.spine2 = s.add("Spine2", spine1, trunkAt(body, hipY + 0.34f * (neckY - hipY) / 0.5f), Part::Trunk);
  k.neckAt = glm::vec3(0.0f, neckY, glm::vec3(rig.uniforms.headPivot).z - 0.01f);
  k.neck = s.add("Neck", k.spine2, k.neckAt, Part::Trunk);
  const glm::vec3 pivot(rig.uniforms.headPivot);
  k.head = s.add("Head", k.neck, pivot, Part::Trunk);
  s.add("HeadTop_End", k.head, pivot + glm::vec3(0, 0.18f, 0), Part::Trunk);
  k.leftEye = s.add("LeftEye", k.head, glm::vec3(rig.uniforms.leftEye), Part::Trunk);
  k.rightEye = s.add("RightEye", k.head, glm::vec3(rig.uniforms.rightEye), Part::Trunk);
  for (const float side : {1.0f, -1.0f}) {
    addArm(k, body, adj, side);
    addLeg(k, generic, side);
  }
  k.childOf.assign(s.joints.size(), -1);
  for (size_t j = 0; j < s.joints.size(); ++j)
    for (size_t c = 0; c < s.joints.size(); ++c)
      if (s.joints[c].parent == int(j)) {
        k.childOf[j] = int(c);
        break;
      }
  k.childOf[size_t(k.spine2)] = k.neck;
  k.childOf[size_t(k.hips)] = k.spine;
  return k;
}

// Both meshes as one graph: the body, then the bust, coincident positions
// joined; `coincident` receives the pairs (bust vertex, body vertex).
Graph joinedGraph(const TriangleMesh& body, const Graph& adj, const TriangleMesh& bust,
                  std::vector<std::pair<uint32_t, uint32_t>>& coincident) {
  const size_t nb = body.vertices.size(), n = nb + bust.vertices.size();
  auto position = [&](size_t v) { return v < nb ? body.vertices[v].position : bust.vertices[v - nb].position; };
  Graph graph = adj;
  graph.resize(n);
  const auto bustAdj = adjacency(bust);
  for (size_t v = 0; v < bustAdj.size(); ++v)
    for (uint32_t w : bustAdj[v]) graph[nb + v].push_back(uint32_t(nb + w));
  std::unordered_map<uint64_t, uint32_t> at;
  auto key = [](glm::vec3 p) {
    const auto q = glm::i64vec3(glm::round(p * 1e5f));
    return uint64_t(q.x * 73856093) ^ uint64_t(q.y * 19349663) ^ uint64_t(q.z * 83492791);
  };
  for (size_t v = 0; v < nb; ++v) at.emplace(key(position(v)), uint32_t(v));
  for (size_t v = nb; v < n; ++v)
    if (auto it = at.find(key(position(v)));
        it != at.end() && glm::length(position(it->second) - position(v)) < 1e-4f) {
      graph[v].push_back(it->second);
      graph[it->second].push_back(uint32_t(v));
      coincident.push_back({uint32_t(v), it->second});
    }
  return graph;
}

// Weights: nearest bone segments among the vertex's part's bones, smoothed
// over the joined graph; a vertex a row, a joint a column (the body's
// vertices, then the bust's).
std::vector<std::vector<float>> skinWeights(const GenericBody& generic, const Graph& adj, const TriangleMesh& bust,
                                            const BodySkeleton& k) {
  const TriangleMesh& body = generic.body;
  const Skeleton& s = k.s;
  std::vector<bool> weighted(s.joints.size(), false);
  for (size_t j = 0; j < s.joints.size(); ++j)
    weighted[j] = k.childOf[j] >= 0 && int(j) != k.head && s.joints[j].name.find("Eye") == std::string::npos;
  auto allowed = [&](Part vertexPart, size_t j) {
    if (!weighted[j]) return false;
    if (s.part[j] == vertexPart) return true;
    const std::string& n = s.joints[j].name;
    if (vertexPart == Part::Trunk)  // the limbs' roots reach into the trunk
      return n == "LeftArm" || n == "RightArm" || n == "LeftUpLeg" || n == "RightUpLeg";
    if (vertexPart == Part::LeftArm) return n == "LeftShoulder" || n == "Spine2";
    if (vertexPart == Part::RightArm) return n == "RightShoulder" || n == "Spine2";
    return n == "Hips";
  };
  const size_t nb = body.vertices.size(), n = nb + bust.vertices.size();
  auto position = [&](size_t v) { return v < nb ? body.vertices[v].position : bust.vertices[v - nb].position; };
  std::vector<std::pair<uint32_t, uint32_t>> coincident;
  const Graph graph = joinedGraph(body, adj, bust, coincident);
  const size_t J = s.joints.size();
  std::vector<std::vector<float>> w(n, std::vector<float>(J, 0.0f));
  for (size_t v = 0; v < n; ++v) {
    const glm::vec3 p = position(v);
    // The neck's end of the bust, where the head's skin meets it, is the Neck's alone.
    if (v >= nb && p.y > generic.cutY - 0.015f) {
      w[v][size_t(k.neck)] = 1.0f;
      continue;
    }
    const Part part = partOf(p, k.crotchY());
    float total = 0.0f;
    for (size_t j = 0; j < J; ++j) {
      if (!allowed(part, j)) continue;
      const float d =
          std::max(segmentDistance(p, s.joints[j].position, s.joints[size_t(k.childOf[j])].position), 0.005f);
      w[v][j] = 1.0f / (d * d * d * d);
      total += w[v][j];
    }
    for (float& x : w[v]) x /= std::max(total, 1e-30f);
  }
  for (int round = 0; round < 3; ++round) {
    std::vector<std::vector<float>> next = w;
    for (size_t v = 0; v < n; ++v) {
      if (graph[v].empty() || (v >= nb && position(v).y > generic.cutY - 0.015f)) continue;
      for (size_t j = 0; j < J; ++j) {
        float sum = 0.0f;
        for (uint32_t u : graph[v]) sum += w[u][j];
        next[v][j] = 0.5f * w[v][j] + 0.5f * sum / float(graph[v].size());
      }
    }
    w = std::move(next);
  }
  for (const auto& [bustVertex, bodyVertex] : coincident) w[bustVertex] = w[bodyVertex];  // one seam, no crack
  return w;
}

// A vertex's four heaviest joints, their weights summing to 1.
void topFour(const std::vector<float>& w, glm::u8vec4& joints, glm::vec4& weights) {
  std::vector<size_t> order(w.size());
  std::iota(order.begin(), order.end(), 0);
  std::partial_sort(order.begin(), order.begin() + 4, order.end(), [&](size_t a, size_t b) { return w[a] > w[b]; });
  float sum = 0.0f;
  for (int k = 0; k < 4; ++k) sum += w[order[size_t(k)]];
  for (int k = 0; k < 4; ++k) {
    joints[k] = uint8_t(order[size_t(k)]);
    weights[k] = w[order[size_t(k)]] / std::max(sum, 1e-30f);
    if (weights[k] < 1e-4f) joints[k] = 0, weights[k] = 0.0f;
  }
  weights /= std::max(weights.x + weights.y + weights.z + weights.w, 1e-30f);
}

// The T-pose: each arm's upper arm, forearm and hand turned straight out;
// every joint's world transform from the generic pose.
std::vector<glm::mat4> tPose(const BodySkeleton& k) {
  const Skeleton& s = k.s;
  const size_t J = s.joints.size();
  std::vector<glm::quat> local(J, glm::quat(1, 0, 0, 0));
  auto joint = [&](const std::string& name) {
    for (size_t j = 0; j < J; ++j)
      if (s.joints[j].name == name) return int(j);
    throw Error(ErrorKind::InvalidInput, "the avatar's skeleton has no " + name);
  };
  for (const char* S : {"Left", "Right"}) {
    const float side = std::string(S) == "Left" ? 1.0f : -1.0f;
    const int upper = k.armRoot.at(S);
    const int fore = k.childOf[size_t(upper)], hand = k.childOf[size_t(fore)];
    // Each segment's far end: the elbow, the wrist, the middle finger's root.
    const std::pair<int, int> chain[] = {{upper, fore}, {fore, hand}, {hand, joint(std::string(S) + "HandMiddle1")}};
    for (const auto& [j, end] : chain) {
      const std::vector<glm::mat4> world = worldPose(s, local);
      const glm::vec3 from(world[size_t(j)] * glm::vec4(s.joints[size_t(j)].position, 1.0f));
      const glm::vec3 to(world[size_t(j)] * glm::vec4(s.joints[size_t(end)].position, 1.0f));
      const glm::quat turn(glm::normalize(to - from), glm::vec3(side, 0.0f, 0.0f));  // from one to the other
      // The turn in the joint's own frame: its parents' pose is a rotation too.
      const glm::quat parent = glm::quat_cast(glm::mat3(world[size_t(j)]));
      local[size_t(j)] = glm::inverse(parent) * turn * parent * local[size_t(j)];
    }
  }
  return worldPose(s, local);
}

// `mesh` skinned (its weights from row `first` on) and stood in `pose`.
void stand(const TriangleMesh& mesh, const std::vector<std::vector<float>>& w, size_t first,
           const std::vector<glm::mat4>& pose, SkinnedMesh& to) {
  to.mesh = mesh;
  to.joints.resize(mesh.vertices.size());
  to.weights.resize(mesh.vertices.size());
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    topFour(w[first + v], to.joints[v], to.weights[v]);
    glm::mat4 m(0.0f);
    for (int k = 0; k < 4; ++k) m += to.weights[v][k] * pose[to.joints[v][k]];
    Vertex& x = to.mesh.vertices[v];
    x.position = glm::vec3(m * glm::vec4(x.position, 1.0f));
    const glm::vec3 nrm = glm::mat3(m) * x.normal;
    x.normal = glm::length(nrm) > 1e-8f ? glm::normalize(nrm) : x.normal;
  }
}

// Colours: clothes from the chest's band of the bust map, hands the neck's
// skin, dark trousers and shoes (a colour a body vertex, as in the generic pose).
std::vector<glm::vec3> bodyColours(const GenericBody& generic, const TriangleMesh& bust, const Image8& bustMap,
                                   const BodySkeleton& k) {
  const TriangleMesh& body = generic.body;
  const Skeleton& s = k.s;
  float bustBottom = 1e30f;
  for (const Vertex& v : bust.vertices) bustBottom = std::min(bustBottom, v.position.y);
  const glm::vec3 clothes = medianColour(
      bust, bustMap, [&](glm::vec3 p) { return p.y < bustBottom + 0.05f && p.z > 0.0f; },
      glm::vec3(0.18f, 0.2f, 0.25f));
  const glm::vec3 skin = medianColour(
      bust, bustMap, [&](glm::vec3 p) { return p.y > generic.cutY - 0.05f && p.z > k.neckAt.z; },
      glm::vec3(0.6f, 0.42f, 0.33f));
  const glm::vec3 trousers(0.05f, 0.055f, 0.07f), shoes(0.02f, 0.02f, 0.02f);
  std::vector<glm::vec3> colours;
  for (size_t v = 0; v < body.vertices.size(); ++v) {
    const glm::vec3 p = body.vertices[v].position;
    const Part part = partOf(p, k.crotchY());
    glm::vec3 c = clothes;
    if (part == Part::LeftArm || part == Part::RightArm) {
      const int upper = k.armRoot.at(part == Part::LeftArm ? "Left" : "Right");
      const glm::vec3 elbow = s.joints[size_t(k.childOf[size_t(upper)])].position;
      const glm::vec3 wrist = s.joints[size_t(k.childOf[size_t(k.childOf[size_t(upper)])])].position;
      c = glm::dot(p - wrist, glm::normalize(wrist - elbow)) > -0.01f ? skin : clothes;
    } else if (p.y < 0.09f) {
      c = shoes;
    } else if (p.y < k.hipY + 0.06f) {
      c = trousers;
    }
    colours.push_back(c);
  }
  return colours;
}

}  // namespace

AvatarBody buildAvatarBody(const GenericBody& generic, const TriangleMesh& bust, const Image8& bustMap,
                           const AnimationRig& rig) {
  if (generic.body.vertices.empty()) throw Error(ErrorKind::InvalidInput, "the generic body is empty");
  if (bust.vertices.empty()) throw Error(ErrorKind::InvalidInput, "the head has no bust to stand a body under");
  const Graph adj = adjacency(generic.body);
  const BodySkeleton k = placeJoints(generic, adj, rig);
  const std::vector<std::vector<float>> w = skinWeights(generic, adj, bust, k);
  const std::vector<glm::mat4> pose = tPose(k);
  AvatarBody out;
  stand(generic.body, w, 0, pose, out.body);
  stand(bust, w, generic.body.vertices.size(), pose, out.bust);
  for (size_t j = 0; j < k.s.joints.size(); ++j) {
    BodyJoint posed = k.s.joints[j];
    posed.position = glm::vec3(pose[j] * glm::vec4(posed.position, 1.0f));
    out.joints.push_back(posed);
  }
  out.hips = k.hips, out.neck = k.neck, out.head = k.head, out.leftEye = k.leftEye, out.rightEye = k.rightEye;
  out.body.colours = bodyColours(generic, bust, bustMap, k);
  return out;
}

}  // namespace facestyler
