#include "calibration/calibrate.h"
#include "core/error.h"
#include "hair/hair_mesh.h"
#include "project/vrml.h"
#include "mesh/mesh_ops.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

using namespace facestyler;

namespace {
const GenericHead& generic() {
  static const GenericHead h = loadMakeHumanHead();
  return h;
}
const HairMesh& hair() {
  static const HairMesh h = buildHairMesh(fitHairHemisphere(generic()));
  return h;
}
std::string formatError(const std::string& text) {
  try {
    parseHairVrml(text, "hair.wrl");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Format);
    return e.what();
  }
  ADD_FAILURE() << "expected an error";
  return {};
}
}  // namespace

TEST(Hair, Has101PointsAnd180TrianglesInClosedRings) {
  EXPECT_EQ(hair().points.size(), 101u);
  EXPECT_EQ(hair().triangleCount(), 180u);
  std::map<std::pair<uint32_t, uint32_t>, int> edges;
  std::set<uint32_t> used;
  for (size_t t = 0; t < hair().indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = hair().indices[t + size_t(k)], b = hair().indices[t + size_t((k + 1) % 3)];
      EXPECT_NE(a, b);
      edges[{std::min(a, b), std::max(a, b)}]++;
      used.insert(a);
    }
  EXPECT_EQ(used.size(), 101u);
  // A cap: the only boundary is slice 20's ring (20 edges); everything else is shared by two triangles.
  size_t boundary = 0;
  for (const auto& [e, n] : edges) {
    EXPECT_LE(n, 2);
    if (n == 1) {
      ++boundary;
      EXPECT_EQ(hairPoints()[e.first].group, 20);
      EXPECT_EQ(hairPoints()[e.second].group, 20);
    }
  }
  EXPECT_EQ(boundary, 20u);
  EXPECT_EQ(int(101) - int(edges.size()) + 180, 1);  // Euler characteristic of a disc
}

TEST(Hair, RingsClimbAndStayOutsideTheSkull) {
  const glm::vec3 top = generic().point({11, 4});
  for (size_t i = 0; i < kHairPointCount; ++i) {
    const FdpId id = hairPoints()[i];
    if (id.group < 26) {
      const auto j = hairPointIndex({uint8_t(id.group + 1), id.index});
      if (j) EXPECT_GT(hair().points[*j].y, hair().points[i].y) << toString(id);
    }
  }
  EXPECT_GT(hair().points[*hairPointIndex({26, 1})].y, top.y);
  // Strip 1 at the back, strip 6 at the person's left, strip 11 at the front.
  EXPECT_LT(hair().points[*hairPointIndex({21, 1})].z, hair().points[*hairPointIndex({21, 11})].z);
  EXPECT_GT(hair().points[*hairPointIndex({21, 6})].x, hair().points[*hairPointIndex({21, 16})].x);
}

TEST(Hair, TrianglesFaceOutwards) {
  const TriangleMesh m = hairRenderMesh(hair(), CylinderProjection::fit(generic().skin));
  const glm::vec3 c = boundsOf(generic().skin).center();
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::vec3 &a = m.vertices[m.indices[t]].position, &b = m.vertices[m.indices[t + 1]].position,
                    &d = m.vertices[m.indices[t + 2]].position;
    EXPECT_GT(glm::dot(glm::cross(b - a, d - a), (a + b + d) / 3.0f - c), 0.0f) << "triangle " << t / 3;
  }
  // No triangle's texture wraps around the cylinder.
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    float lo = 9, hi = -9;
    for (int k = 0; k < 3; ++k) {
      lo = std::min(lo, m.vertices[m.indices[t + size_t(k)]].uv.x);
      hi = std::max(hi, m.vertices[m.indices[t + size_t(k)]].uv.x);
    }
    EXPECT_LT(hi - lo, 0.5f);
  }
}

TEST(Vrml, RoundTripsTheHair) {
  const TriangleMesh m = hairRenderMesh(hair(), CylinderProjection::fit(generic().skin));
  const VrmlHair back = parseHairVrml(formatHairVrml({m, "hair.png"}), "hair.wrl");
  EXPECT_EQ(back.textureUrl, "hair.png");
  ASSERT_EQ(back.mesh.vertices.size(), m.vertices.size());
  EXPECT_EQ(back.mesh.indices, m.indices);
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    EXPECT_LT(glm::length(back.mesh.vertices[i].position - m.vertices[i].position), 1e-6f);
    EXPECT_LT(glm::length(back.mesh.vertices[i].uv - m.vertices[i].uv), 1e-6f);
    EXPECT_LT(glm::length(back.mesh.vertices[i].normal - m.vertices[i].normal), 1e-5f);
  }
}

TEST(Vrml, WritesTheThesisStructure) {
  const std::string text = formatHairVrml({makeQuad(1, 1), "t.png"});
  for (const char* part :
       {"#VRML V2.0 utf8", "Shape {", "appearance Appearance {", "material Material {", "texture ImageTexture {",
        "url \"t.png\"", "geometry IndexedFaceSet {", "ccw FALSE", "coord Coordinate { point [", "normalPerVertex TRUE",
        "normal Normal { vector [", "texCoord TextureCoordinate { point [", "coordIndex [", ", -1,"})
    EXPECT_NE(text.find(part), std::string::npos) << part;
}

TEST(Vrml, StrictLoaderNamesTheLine) {
  const std::string good = formatHairVrml({makeQuad(1, 1), "t.png"});
  // Out-of-range index.
  std::string bad = good;
  bad.replace(bad.find("0, 2, 1, -1"), 11, "0, 2, 9, -1");
  std::string e = formatError(bad);
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
  EXPECT_NE(e.find("hair.wrl:"), std::string::npos) << e;
  // ccw TRUE is not the thesis structure.
  bad = good;
  bad.replace(bad.find("ccw FALSE"), 9, "ccw TRUE");
  e = formatError(bad);
  EXPECT_NE(e.find("'TRUE'"), std::string::npos) << e;
  // Missing header, quads, wrong counts, truncation.
  formatError(good.substr(good.find('\n') + 1));
  bad = good;
  bad.replace(bad.find("0, 2, 1, -1"), 11, "0, 2, 1, 3, -1");
  formatError(bad);
  formatError(good.substr(0, good.size() / 2));
  bad = good;
  bad.replace(bad.find("normal Normal { vector [\n"), 25, "normal Normal { vector [\n 0 0 1,\n");
  formatError(bad);
}
