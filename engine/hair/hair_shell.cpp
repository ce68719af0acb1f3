#include "hair/hair_shell.h"

#include "mesh/mesh_ops.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace facestyler {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr int kColumns = 96;  // longitudes
constexpr int kRows = 28;     // hairline to crown

// Longitude theta: 0 at the back (-z), pi / 2 at the person's left (+x), pi at the face.
glm::vec3 direction(float theta, float phi) {
  return {std::cos(phi) * std::sin(theta), std::sin(phi), -std::cos(phi) * std::cos(theta)};
}

void angles(const glm::vec3& d, float& theta, float& phi) {
  const glm::vec3 n = glm::normalize(d);
  phi = std::asin(std::clamp(n.y, -1.0f, 1.0f));
  theta = std::atan2(n.x, -n.z);
  if (theta < 0.0f) theta += 2.0f * kPi;
}

// Distance along the ray from `o` in unit direction `d` to the mesh, or 0 if it misses.
float rayHit(const HairMesh& mesh, const glm::vec3& o, const glm::vec3& d) {
  float best = 0.0f;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::vec3 &a = mesh.points[mesh.indices[t]], &b = mesh.points[mesh.indices[t + 1]],
                    &c = mesh.points[mesh.indices[t + 2]];
    const glm::vec3 e1 = b - a, e2 = c - a, p = glm::cross(d, e2);
    const float det = glm::dot(e1, p);
    if (std::abs(det) < 1e-12f) continue;
    const glm::vec3 s = o - a;
    const float u = glm::dot(s, p) / det;
    if (u < -1e-4f || u > 1.0001f) continue;
    const glm::vec3 q = glm::cross(s, e1);
    const float v = glm::dot(d, q) / det;
    if (v < -1e-4f || u + v > 1.0001f) continue;
    const float dist = glm::dot(e2, q) / det;
    if (dist > 0.0f) best = std::max(best, dist);
  }
  return best;
}

// A periodic piecewise-linear function of longitude through (theta, value) knots.
float periodic(const std::vector<std::pair<float, float>>& knots, float theta) {
  for (size_t i = 0; i < knots.size(); ++i) {
    const auto& [t0, v0] = knots[i];
    const auto& [t1raw, v1] = knots[(i + 1) % knots.size()];
    const float t1 = i + 1 == knots.size() ? t1raw + 2.0f * kPi : t1raw;
    float t = theta;
    if (t < t0) t += 2.0f * kPi;
    if (t >= t0 && t <= t1) {
      const float f = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0f;
      const float s = f * f * (3.0f - 2.0f * f);  // smooth between knots
      return v0 + (v1 - v0) * s;
    }
  }
  return knots.front().second;
}

// The hairline as latitude over longitude, (theta, phi) knots sorted by theta.
std::vector<std::pair<float, float>> hairline(const GenericHead& head, const glm::vec3& centre,
                                              const HairStyle& style) {
  auto P = [&](int g, int i) { return head.point({uint8_t(g), uint8_t(i)}); };
  // The forehead's border in front,
  // the temples, above (or, for longer hair, beside) the ears, then down to
  // the nape or lower behind them.
  auto knot = [&](const glm::vec3& p) {
    float theta = 0.0f, phi = 0.0f;
    angles(p - centre, theta, phi);
    return std::pair{theta, phi};
  };
  auto latitudeAt = [&](float theta, float y) {
    // The latitude of height y on the skull's side at this longitude.
    const glm::vec3 d = direction(theta, 0.0f);
    const float r = std::max(0.03f, skinExtentAlong(head.skin, centre, d));
    return std::atan2(y - centre.y, r);
  };
  const float earTop = 0.5f * (P(10, 1).y + P(10, 2).y);
  const auto front = knot(P(11, 1)), left = knot(P(11, 3)), right = knot(P(11, 2));
  const auto earL = knot(P(10, 1)), earR = knot(P(10, 2));
  const auto backL = knot(P(10, 3)), backR = knot(P(10, 4));
  const float sideY = style.overEars ? std::max(style.bottomY, P(10, 5).y) : earTop + 0.008f;
  const float behindOffset = 0.35f;  // radians past the ear's back towards the nape
  std::vector<std::pair<float, float>> line = {
      {0.0f, latitudeAt(0.0f, style.bottomY)},
      {backL.first - behindOffset, latitudeAt(backL.first - behindOffset, style.bottomY)},
      {backL.first, latitudeAt(backL.first, std::max(style.bottomY, sideY - 0.01f))},
      {earL.first, latitudeAt(earL.first, sideY)},
      {left.first, left.second},
      {front.first, front.second},
      {right.first, right.second},
      {earR.first, latitudeAt(earR.first, sideY)},
      {backR.first, latitudeAt(backR.first, std::max(style.bottomY, sideY - 0.01f))},
      {backR.first + behindOffset, latitudeAt(backR.first + behindOffset, style.bottomY)},
  };
  std::sort(line.begin(), line.end());

  return line;
}

// The shell's grid: each vertex's direction from the centre, its radius and
// the skin's below it, and its edge (0 on the hairline).
struct ShellGrid {
  std::vector<glm::vec3> dirs;
  std::vector<float> radius, skin, edge;
};

ShellGrid shellGrid(const GenericHead& head, const HairMesh& thesis, const glm::vec3& centre,
                    const std::vector<std::pair<float, float>>& line, float volume) {
  ShellGrid g;
  std::vector<glm::vec3>& dirs = g.dirs;
  std::vector<float>&radius = g.radius, &skin = g.skin, &edge = g.edge;
  // Radius per grid vertex: on the thesis mesh where it covers the direction,
  // else off the skin; thicker for longer hair, thin at the hairline.
  dirs.resize(size_t(kColumns) * kRows);
  radius.resize(dirs.size());
  skin.resize(dirs.size());
  edge.resize(dirs.size());
  for (int c = 0; c < kColumns; ++c) {
    const float theta = 2.0f * kPi * float(c) / float(kColumns);
    const float phi0 = periodic(line, theta), phi1 = 0.5f * kPi - 0.06f;
    for (int r = 0; r < kRows; ++r) {
      const float t = float(r) / float(kRows - 1);
      const size_t i = size_t(r) * kColumns + size_t(c);
      dirs[i] = direction(theta, phi0 + (phi1 - phi0) * t);
      skin[i] = skinExtentAlong(head.skin, centre, dirs[i]);
      const float thick = 0.0015f + (volume - 0.0015f) * std::clamp(t / 0.18f, 0.0f, 1.0f);
      // Near its edge the shell comes down onto the skin (no gap to see under).
      const float onto = std::clamp(t / 0.3f, 0.0f, 1.0f);
      radius[i] = skin[i] + thick +
                  (std::max(rayHit(thesis, centre, dirs[i]), skin[i] + thick) - skin[i] - thick) * onto * onto *
                      (3.0f - 2.0f * onto);
      edge[i] = std::clamp(t / 0.12f, 0.0f, 1.0f);
    }
  }
  // Smoothed (periodic in longitude), never closer to the skin than a millimetre.
  for (int pass = 0; pass < 6; ++pass) {
    std::vector<float> next = radius;
    for (int r = 1; r + 1 < kRows; ++r)
      for (int c = 0; c < kColumns; ++c) {
        const size_t i = size_t(r) * kColumns + size_t(c);
        const float sum = radius[i - kColumns] + radius[i + kColumns] +
                          radius[size_t(r) * kColumns + size_t((c + 1) % kColumns)] +
                          radius[size_t(r) * kColumns + size_t((c + kColumns - 1) % kColumns)];
        next[i] = std::max(0.5f * radius[i] + 0.125f * sum, skin[i] + 0.001f);
      }
    radius.swap(next);
  }
  return g;
}

// The grid and a pole at the crown as a mesh, oriented outwards.
HairShell shellMesh(const GenericHead& head, const HairMesh& thesis, const glm::vec3& centre, const ShellGrid& g,
                    float volume) {
  const std::vector<glm::vec3>& dirs = g.dirs;
  const std::vector<float>&radius = g.radius, &edge = g.edge;
  HairShell shell;
  TriangleMesh& m = shell.mesh;
  for (size_t i = 0; i < dirs.size(); ++i) {
    m.vertices.push_back({centre + dirs[i] * radius[i], glm::vec3(0.0f), glm::vec2(0.0f)});
    shell.edge.push_back(edge[i]);
  }
  const glm::vec3 up(0.0f, 1.0f, 0.0f);
  const float crown = std::max(rayHit(thesis, centre, up), skinExtentAlong(head.skin, centre, up) + volume);
  const auto pole = uint32_t(m.vertices.size());
  m.vertices.push_back({centre + up * crown, glm::vec3(0.0f), glm::vec2(0.0f)});
  shell.edge.push_back(1.0f);
  auto at = [](int r, int c) { return uint32_t(r * kColumns + (c % kColumns)); };
  for (int r = 0; r + 1 < kRows; ++r)
    for (int c = 0; c < kColumns; ++c) {
      // Counter-clockwise seen from outside (longitude grows towards the person's left).
      m.indices.insert(m.indices.end(), {at(r, c), at(r + 1, c), at(r, c + 1)});
      m.indices.insert(m.indices.end(), {at(r, c + 1), at(r + 1, c), at(r + 1, c + 1)});
    }
  for (int c = 0; c < kColumns; ++c) m.indices.insert(m.indices.end(), {at(kRows - 1, c), pole, at(kRows - 1, c + 1)});
  // Orient outwards whatever the convention above came to.
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const glm::vec3 &a = m.vertices[m.indices[t]].position, &b = m.vertices[m.indices[t + 1]].position,
                    &d = m.vertices[m.indices[t + 2]].position;
    if (glm::dot(glm::cross(b - a, d - a), (a + b + d) / 3.0f - centre) < 0.0f)
      std::swap(m.indices[t + 1], m.indices[t + 2]);
  }
  computeNormals(m);
  return shell;
}

}  // namespace

HairShell buildHairShell(const GenericHead& head, const HairMesh& thesis, const HairStyle& style) {
  const glm::vec3 centre = skullCentre(head);
  const float volume = style.length == HairLength::Short ? 0.006f : style.length == HairLength::Jaw ? 0.009f : 0.012f;
  const ShellGrid grid = shellGrid(head, thesis, centre, hairline(head, centre, style), volume);
  return shellMesh(head, thesis, centre, grid, volume);
}

CylinderProjection shellCylinder(const HairShell& shell, const CylinderProjection& headCylinder) {
  CylinderProjection c = headCylinder;
  float lo = 1e30f, hi = -1e30f, r = 0.0f;
  for (const Vertex& v : shell.mesh.vertices) {
    lo = std::min(lo, v.position.y);
    hi = std::max(hi, v.position.y);
    r = std::max(r, glm::length(glm::vec2(v.position.x, v.position.z) - c.axis));
  }
  const float margin = 0.02f * (hi - lo);
  c.yTop = hi + margin;
  c.yBottom = lo - margin;
  c.radiusMax = r * 1.02f + 1e-6f;
  return c;
}

void mapHairShell(HairShell& shell, const CylinderProjection& cylinder) {
  TriangleMesh& m = shell.mesh;
  for (Vertex& v : m.vertices) v.uv = cylinder.uv(v.position);
  const auto pole = uint32_t(m.vertices.size() - 1);  // the crown, last (buildHairShell)
  splitAtSeam(m, pole, [&](uint32_t source) { shell.edge.push_back(shell.edge[source]); });
}

}  // namespace facestyler
