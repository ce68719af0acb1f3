#include "head/bust.h"

#include "mesh/mesh_ops.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace facestyler {
namespace {

// The loop's vertices ordered by angle about the vertical axis through `centre`, from -pi.
std::vector<uint32_t> byAngle(const std::vector<uint32_t>& loop, const TriangleMesh& mesh, glm::vec2 centre) {
  std::vector<uint32_t> out = loop;
  auto angle = [&](uint32_t v) {
    const glm::vec3& p = mesh.vertices[v].position;
    return std::atan2(p.z - centre.y, p.x - centre.x);
  };
  std::sort(out.begin(), out.end(), [&](uint32_t a, uint32_t b) { return angle(a) < angle(b); });
  return out;
}

glm::vec3 centroid(const std::vector<uint32_t>& loop, const TriangleMesh& mesh) {
  glm::vec3 c(0.0f);
  for (uint32_t v : loop) c += mesh.vertices[v].position;
  return loop.empty() ? c : c / float(loop.size());
}

}  // namespace

TriangleMesh cutBust(const TriangleMesh& body, float cutY, float depth, float halfWidth) {
  TriangleMesh bust = extractTriangles(body, [&](const Vertex& v) {
    return v.position.y < cutY && v.position.y > cutY - depth && std::abs(v.position.x) < halfWidth;
  });
  if (bust.vertices.empty()) return bust;
  keepLargestComponent(bust);
  bust = extractTriangles(bust, [](const Vertex&) { return true; });  // compact
  computeNormals(bust);
  // Outward winding: the chest's most forward point faces forward.
  size_t front = 0;
  for (size_t v = 1; v < bust.vertices.size(); ++v)
    if (bust.vertices[v].position.z > bust.vertices[front].position.z) front = v;
  if (bust.vertices[front].normal.z < 0.0f) {
    for (size_t t = 0; t + 2 < bust.indices.size(); t += 3) std::swap(bust.indices[t + 1], bust.indices[t + 2]);
    computeNormals(bust);
  }
  return bust;
}

TriangleMesh joinBust(const TriangleMesh& generic, const TriangleMesh& skin) {
  if (generic.vertices.empty() || skin.vertices.empty()) return {};
  TriangleMesh bust = generic;
  const size_t ownTriangles = bust.indices.size();
  // The neck ring: the skin's lowest boundary loop.
  const auto skinLoops = boundaryLoops(skin);
  const std::vector<uint32_t>* ring = nullptr;
  float lowest = 1e30f;
  for (const auto& loop : skinLoops)
    for (uint32_t v : loop)
      if (skin.vertices[v].position.y < lowest) {
        lowest = skin.vertices[v].position.y;
        ring = &loop;
      }
  const auto loops = boundaryLoops(bust);
  if (!ring || loops.empty()) return {};
  // The bust's top opening: the loop highest up.
  size_t top = 0;
  for (size_t i = 1; i < loops.size(); ++i)
    if (centroid(loops[i], bust).y > centroid(loops[top], bust).y) top = i;
  const glm::vec3 rc = centroid(*ring, skin);
  const glm::vec2 axis(rc.x, rc.z);
  // The ring's positions and normals, copied in.
  const auto base = uint32_t(bust.vertices.size());
  const std::vector<uint32_t> upper = byAngle(*ring, skin, axis);
  for (uint32_t v : upper) bust.vertices.push_back(skin.vertices[v]);
  std::vector<uint32_t> upperIndex(upper.size());
  std::iota(upperIndex.begin(), upperIndex.end(), base);
  const std::vector<uint32_t> lower = byAngle(loops[top], bust, axis);
  auto angleOf = [&](const glm::vec3& p) { return std::atan2(p.z - axis.y, p.x - axis.x); };
  // Zipper between the two loops by angle: each step one triangle.
  size_t i = 0, j = 0;
  const size_t nl = lower.size(), nu = upperIndex.size();
  while (i < nl || j < nu) {
    const uint32_t l0 = lower[i % nl], u0 = upperIndex[j % nu];
    const float nextLower =
        i < nl ? angleOf(bust.vertices[lower[(i + 1) % nl]].position) + (i + 1 >= nl ? 6.2831853f : 0.0f) : 1e9f;
    const float nextUpper =
        j < nu ? angleOf(bust.vertices[upperIndex[(j + 1) % nu]].position) + (j + 1 >= nu ? 6.2831853f : 0.0f) : 1e9f;
    if (nextLower <= nextUpper) {
      bust.indices.insert(bust.indices.end(), {l0, lower[(i + 1) % nl], u0});
      ++i;
    } else {
      bust.indices.insert(bust.indices.end(), {l0, upperIndex[(j + 1) % nu], u0});
      ++j;
    }
  }
  // The other openings capped with a fan from their centre.
  for (size_t k = 0; k < loops.size(); ++k) {
    if (k == top) continue;
    const auto centre = uint32_t(bust.vertices.size());
    bust.vertices.push_back({centroid(loops[k], bust), glm::vec3(0.0f), glm::vec2(0.0f)});
    for (size_t e = 0; e < loops[k].size(); ++e)
      bust.indices.insert(bust.indices.end(), {loops[k][e], loops[k][(e + 1) % loops[k].size()], centre});
  }
  // The new triangles outward: away from the bust's vertical axis (on the caps, from its middle).
  const Bounds b = boundsOf(bust);
  const glm::vec3 mid = b.center();
  for (size_t t = ownTriangles; t + 2 < bust.indices.size(); t += 3) {
    const glm::vec3 &p0 = bust.vertices[bust.indices[t]].position, &p1 = bust.vertices[bust.indices[t + 1]].position,
                    &p2 = bust.vertices[bust.indices[t + 2]].position;
    const glm::vec3 c = (p0 + p1 + p2) / 3.0f;
    glm::vec3 out = c - glm::vec3(rc.x, c.y, rc.z);
    if (glm::length(out) < 1e-4f) out = c - mid;
    if (glm::dot(glm::cross(p1 - p0, p2 - p0), out) < 0.0f) std::swap(bust.indices[t + 1], bust.indices[t + 2]);
  }
  computeNormals(bust);
  for (size_t k = 0; k < upper.size(); ++k) bust.vertices[base + k].normal = skin.vertices[upper[k]].normal;
  return bust;
}

}  // namespace facestyler
