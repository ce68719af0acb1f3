#include "mesh/mesh_ops.h"

#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

namespace facestyler {

TriangleMesh weldVertices(const TriangleMesh& mesh, float epsilon, std::vector<uint32_t>* remapOut,
                          const std::vector<glm::vec3>& keepApart) {
  struct Key {
    long long x, y, z;
    bool operator<(const Key& o) const { return std::tie(x, y, z) < std::tie(o.x, o.y, o.z); }
  };
  const double inv = 1.0 / double(epsilon);
  auto keyOf = [&](const glm::vec3& p) { return Key{std::llround(p.x * inv), std::llround(p.y * inv), std::llround(p.z * inv)}; };
  std::set<Key> apart;
  for (const glm::vec3& p : keepApart) apart.insert(keyOf(p));
  std::map<Key, uint32_t> seen;
  std::vector<uint32_t> remap(mesh.vertices.size());
  TriangleMesh out;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const glm::vec3& p = mesh.vertices[i].position;
    const Key k = keyOf(p);
    if (apart.count(k)) {
      remap[i] = uint32_t(out.vertices.size());
      out.vertices.push_back(mesh.vertices[i]);
      continue;
    }
    auto [it, inserted] = seen.try_emplace(k, uint32_t(out.vertices.size()));
    if (inserted) out.vertices.push_back(mesh.vertices[i]);
    remap[i] = it->second;
  }
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t a = remap[mesh.indices[t]], b = remap[mesh.indices[t + 1]], c = remap[mesh.indices[t + 2]];
    if (a == b || b == c || a == c) continue;
    out.indices.insert(out.indices.end(), {a, b, c});
  }
  if (remapOut) *remapOut = std::move(remap);
  return out;
}

TriangleMesh extractTriangles(const TriangleMesh& mesh, const std::function<bool(const Vertex&)>& keep,
                              std::vector<uint32_t>* keptOut) {
  std::vector<int64_t> newIndex(mesh.vertices.size(), -1);
  std::vector<uint32_t> kept;
  TriangleMesh out;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t tri[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    if (!keep(mesh.vertices[tri[0]]) || !keep(mesh.vertices[tri[1]]) || !keep(mesh.vertices[tri[2]])) continue;
    for (uint32_t v : tri) {
      if (newIndex[v] < 0) {
        newIndex[v] = int64_t(out.vertices.size());
        out.vertices.push_back(mesh.vertices[v]);
        kept.push_back(v);
      }
      out.indices.push_back(uint32_t(newIndex[v]));
    }
  }
  if (keptOut) *keptOut = std::move(kept);
  return out;
}

size_t keepLargestComponent(TriangleMesh& mesh) {
  std::vector<uint32_t> parent(mesh.vertices.size());
  for (uint32_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto find = [&](uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    for (size_t c = 1; c < 3; ++c) parent[find(mesh.indices[t + c])] = find(mesh.indices[t]);
  std::unordered_map<uint32_t, size_t> triangles;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) ++triangles[find(mesh.indices[t])];
  uint32_t largest = 0;
  size_t most = 0;
  for (const auto& [root, n] : triangles)
    if (n > most || (n == most && root < largest)) {
      most = n;
      largest = root;
    }
  std::vector<uint32_t> kept;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    if (find(mesh.indices[t]) == largest) kept.insert(kept.end(), mesh.indices.begin() + long(t), mesh.indices.begin() + long(t) + 3);
  const size_t dropped = (mesh.indices.size() - kept.size()) / 3;
  mesh.indices = std::move(kept);
  return dropped;
}

std::vector<std::vector<uint32_t>> boundaryLoops(const TriangleMesh& mesh) {
  std::map<std::pair<uint32_t, uint32_t>, int> edgeUse;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      uint32_t a = mesh.indices[t + size_t(k)], b = mesh.indices[t + size_t((k + 1) % 3)];
      edgeUse[{std::min(a, b), std::max(a, b)}]++;
    }
  std::unordered_multimap<uint32_t, uint32_t> adjacency;
  for (const auto& [e, n] : edgeUse)
    if (n == 1) {
      adjacency.emplace(e.first, e.second);
      adjacency.emplace(e.second, e.first);
    }
  std::vector<std::vector<uint32_t>> loops;
  std::unordered_map<uint32_t, bool> visited;
  for (const auto& [start, unused] : adjacency) {
    (void)unused;
    if (visited[start]) continue;
    std::vector<uint32_t> loop;
    std::vector<uint32_t> stack{start};
    while (!stack.empty()) {
      const uint32_t v = stack.back();
      stack.pop_back();
      if (visited[v]) continue;
      visited[v] = true;
      loop.push_back(v);
      auto [lo, hi] = adjacency.equal_range(v);
      for (auto it = lo; it != hi; ++it)
        if (!visited[it->second]) stack.push_back(it->second);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

size_t countFlippedTriangles(const TriangleMesh& before, const TriangleMesh& after) {
  size_t flipped = 0;
  for (size_t t = 0; t + 2 < before.indices.size(); t += 3) {
    auto normal = [&](const TriangleMesh& m) {
      const glm::vec3& a = m.vertices[m.indices[t]].position;
      const glm::vec3& b = m.vertices[m.indices[t + 1]].position;
      const glm::vec3& c = m.vertices[m.indices[t + 2]].position;
      return glm::cross(b - a, c - a);
    };
    const glm::vec3 n0 = normal(before), n1 = normal(after);
    if (glm::dot(n0, n1) <= 0.0f && glm::length(n0) > 0.0f) ++flipped;
  }
  return flipped;
}

Bounds boundsOf(const TriangleMesh& mesh) {
  Bounds b;
  for (const Vertex& v : mesh.vertices) b.add(v.position);
  return b;
}

}  // namespace facestyler
