// The cylinder's seam, one rule for every mesh on it (projection/cylinder.h),
// and meshes joined (mesh/triangle_mesh.h).
#include "mesh/triangle_mesh.h"
#include "projection/cylinder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace facestyler {
namespace {

// A band around a vertical axis: `n` columns, two rings, uv on the cylinder.
TriangleMesh band(int n, const CylinderProjection& cyl) {
  TriangleMesh m;
  for (int ring = 0; ring < 2; ++ring)
    for (int i = 0; i < n; ++i) {
      const float a = 2.0f * std::numbers::pi_v<float> * (float(i) + 0.5f) / float(n);
      const glm::vec3 p(std::sin(a), float(ring), std::cos(a));
      m.vertices.push_back({p, glm::vec3(0.0f), cyl.uv(p)});
    }
  for (int i = 0; i < n; ++i) {
    const auto a = uint32_t(i), b = uint32_t((i + 1) % n), c = uint32_t(n + i), d = uint32_t(n + (i + 1) % n);
    m.indices.insert(m.indices.end(), {a, b, c, b, d, c});
  }
  return m;
}

CylinderProjection unitCylinder() {
  CylinderProjection c;
  c.yTop = 1.5f;
  c.yBottom = -0.5f;
  c.radiusMax = 1.5f;
  return c;
}

TEST(CylinderSeam, ATriangleSpanningMoreThanHalfTheTurnCrossesIt) {
  EXPECT_TRUE(crossesSeam(0.02f, 0.97f, 0.99f));
  EXPECT_FALSE(crossesSeam(0.40f, 0.60f, 0.89f));
  EXPECT_FALSE(crossesSeam(0.25f, 0.75f, 0.5f));  // exactly half: one side
}

TEST(CylinderSeam, SplitGivesEveryTriangleAnUnbrokenU) {
  const CylinderProjection cyl = unitCylinder();
  TriangleMesh m = band(12, cyl);
  const size_t before = m.vertices.size();
  std::vector<uint32_t> sources;
  splitAtSeam(m, std::nullopt, [&](uint32_t s) { sources.push_back(s); });
  // The two triangles across the seam take copies of their two vertices under it, shared.
  EXPECT_EQ(m.vertices.size(), before + 2);
  EXPECT_EQ(sources.size(), 2u);
  for (size_t i = 0; i < sources.size(); ++i) {
    const Vertex& copy = m.vertices[before + i];
    EXPECT_EQ(copy.position, m.vertices[sources[i]].position);
    EXPECT_NEAR(copy.uv.x, m.vertices[sources[i]].uv.x + 1.0f, 1e-6f);
  }
  for (size_t t = 0; t < m.indices.size(); t += 3)
    EXPECT_FALSE(crossesSeam(m.vertices[m.indices[t]].uv.x, m.vertices[m.indices[t + 1]].uv.x,
                             m.vertices[m.indices[t + 2]].uv.x))
        << "triangle " << t / 3;
  // withCylinderUvs is the same split on the cylinder's uv.
  TriangleMesh plain = band(12, cyl);
  for (Vertex& v : plain.vertices) v.uv = {};
  EXPECT_EQ(withCylinderUvs(plain, cyl).vertices.size(), before + 2);
}

TEST(CylinderSeam, APoleGetsACopyInEachTriangleBetweenItsNeighbours) {
  const CylinderProjection cyl = unitCylinder();
  TriangleMesh m = band(8, cyl);
  const auto pole = uint32_t(m.vertices.size());
  m.vertices.push_back({glm::vec3(0.0f, 1.2f, 0.0f), glm::vec3(0.0f), glm::vec2(0.5f, 0.0f)});
  for (uint32_t i = 0; i < 8; ++i) m.indices.insert(m.indices.end(), {8 + i, 8 + (i + 1) % 8, pole});
  splitAtSeam(m, pole);
  size_t poleCopies = 0;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const uint32_t* tri = &m.indices[t];
    EXPECT_FALSE(crossesSeam(m.vertices[tri[0]].uv.x, m.vertices[tri[1]].uv.x, m.vertices[tri[2]].uv.x));
    if (m.vertices[tri[2]].position.y > 1.1f) {
      ++poleCopies;
      EXPECT_NE(tri[2], pole);
      const float lo = std::min(m.vertices[tri[0]].uv.x, m.vertices[tri[1]].uv.x);
      const float hi = std::max(m.vertices[tri[0]].uv.x, m.vertices[tri[1]].uv.x);
      EXPECT_GE(m.vertices[tri[2]].uv.x, lo);
      EXPECT_LE(m.vertices[tri[2]].uv.x, hi);
    }
  }
  EXPECT_EQ(poleCopies, 8u);
}

TEST(CylinderSeam, DrawnWholeOnEachSide) {
  std::vector<std::array<float, 3>> drawn;
  auto u = [](float& v) -> float& { return v; };
  auto draw = [&](const std::array<float, 3>& t) { drawn.push_back(t); };
  drawAcrossSeam(std::array{0.4f, 0.5f, 0.6f}, u, draw);
  ASSERT_EQ(drawn.size(), 1u);
  drawAcrossSeam(std::array{0.05f, 0.95f, 0.9f}, u, draw);
  ASSERT_EQ(drawn.size(), 3u);
  EXPECT_FLOAT_EQ(drawn[1][0], 1.05f);  // lifted past 1
  EXPECT_FLOAT_EQ(drawn[1][1], 0.95f);
  EXPECT_NEAR(drawn[2][0], 0.05f, 1e-6f);  // and shifted back
  EXPECT_NEAR(drawn[2][1], -0.05f, 1e-6f);
}

TEST(AppendMesh, TheSecondMeshIndexesItsOwnVertices) {
  TriangleMesh a = makeQuad(1.0f, 1.0f);
  const TriangleMesh b = makeCube(1.0f);
  const size_t av = a.vertices.size(), ai = a.indices.size();
  appendMesh(a, b);
  ASSERT_EQ(a.vertices.size(), av + b.vertices.size());
  ASSERT_EQ(a.indices.size(), ai + b.indices.size());
  for (size_t i = 0; i < b.indices.size(); ++i) {
    EXPECT_EQ(a.indices[ai + i], b.indices[i] + av);
    EXPECT_EQ(a.vertices[a.indices[ai + i]].position, b.vertices[b.indices[i]].position);
  }
}

}  // namespace
}  // namespace facestyler
