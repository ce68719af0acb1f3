#include "project/vrml.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "project/text_reader.h"

#include <cmath>
#include <cstdio>

namespace facestyler {

std::string formatHairVrml(const VrmlHair& hair) {
  const TriangleMesh& m = hair.mesh;
  std::string s;
  char buf[128];
  s += "#VRML V2.0 utf8\n#\n# Face Styler hair (thesis Appendix D structure)\n\n";
  s += "Shape {\n  appearance Appearance {\n    material Material {\n    } #material\n";
  s += "    texture ImageTexture {\n      url \"" + hair.textureUrl + "\"\n    } #texture\n  } #appearance\n";
  s += "  geometry IndexedFaceSet {\n    ccw FALSE\n    coord Coordinate { point [\n";
  for (const Vertex& v : m.vertices) {
    std::snprintf(buf, sizeof buf, "      %.7g %.7g %.7g,\n", v.position.x, v.position.y, v.position.z);
    s += buf;
  }
  s += "    ] } #coord\n    normalPerVertex TRUE\n    normal Normal { vector [\n";
  for (const Vertex& v : m.vertices) {
    std::snprintf(buf, sizeof buf, "      %.6f %.6f %.6f,\n", v.normal.x, v.normal.y, v.normal.z);
    s += buf;
  }
  s += "    ] } #normal\n    texCoord TextureCoordinate { point [\n";
  for (const Vertex& v : m.vertices) {
    std::snprintf(buf, sizeof buf, "      %.7g %.7g,\n", v.uv.x, 1.0f - v.uv.y);  // VRML: t points up
    s += buf;
  }
  s += "    ] } #texCoord\n    coordIndex [\n";
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    // ccw FALSE: clockwise seen from outside.
    std::snprintf(buf, sizeof buf, "      %u, %u, %u, -1,\n", m.indices[t], m.indices[t + 2], m.indices[t + 1]);
    s += buf;
  }
  s += "    ] #coordIndex\n  } #geometry\n}\n";
  return s;
}

void writeHairVrml(const std::filesystem::path& path, const VrmlHair& hair) {
  if (hair.textureUrl.find('"') != std::string::npos)
    throwFileError(ErrorKind::InvalidInput, path.string(), "texture url must not contain '\"'");
  writeFileAtomically(path, formatHairVrml(hair));
}

namespace {

std::vector<double> readNumberList(TextReader& r) {
  r.expectSymbol('[');
  std::vector<double> values;
  while (!r.acceptSymbol(']')) {
    if (r.acceptSymbol(',')) continue;
    if (r.atEnd()) r.fail("list is not closed with ']'");
    values.push_back(r.expectNumber());
  }
  return values;
}

void expectNode(TextReader& r, std::string_view field, std::string_view type) {
  r.expectWord(field);
  r.expectWord(type);
  r.expectSymbol('{');
}

// `field Type { list [ numbers ] }`: the numbers and the line they start on.
struct NumberNode {
  std::vector<double> values;
  int line = 0;
};
NumberNode readNumberNode(TextReader& r, std::string_view field, std::string_view type, std::string_view list) {
  expectNode(r, field, type);
  r.expectWord(list);
  NumberNode node;
  node.line = r.peek().line;
  node.values = readNumberList(r);
  r.expectSymbol('}');
  return node;
}

}  // namespace

VrmlHair parseHairVrml(std::string_view text, const std::string& fileName) {
  if (text.substr(0, 15) != "#VRML V2.0 utf8")
    throw Error(ErrorKind::Format, fileName + ":1: expected the header '#VRML V2.0 utf8'");
  TextReader r(text, fileName, '#', "{}[],");
  VrmlHair hair;
  r.expectWord("Shape");
  r.expectSymbol('{');
  expectNode(r, "appearance", "Appearance");
  expectNode(r, "material", "Material");
  r.expectSymbol('}');
  expectNode(r, "texture", "ImageTexture");
  r.expectWord("url");
  hair.textureUrl = r.expectString();
  r.expectSymbol('}');
  r.expectSymbol('}');
  expectNode(r, "geometry", "IndexedFaceSet");
  r.expectWord("ccw");
  r.expectWord("FALSE");
  const NumberNode coord = readNumberNode(r, "coord", "Coordinate", "point");
  r.expectWord("normalPerVertex");
  r.expectWord("TRUE");
  const NumberNode normal = readNumberNode(r, "normal", "Normal", "vector");
  const NumberNode texCoord = readNumberNode(r, "texCoord", "TextureCoordinate", "point");
  r.expectWord("coordIndex");
  r.expectSymbol('[');
  std::vector<std::pair<long long, int>> indices;  // value, line
  while (!r.acceptSymbol(']')) {
    if (r.acceptSymbol(',')) continue;
    if (r.atEnd()) r.fail("coordIndex is not closed with ']'");
    const int line = r.peek().line;
    const double v = r.expectNumber();
    if (v != std::floor(v)) r.failAt(line, "coordIndex entries must be integers");
    // (beyond what a long long holds the conversion is undefined; no index is near it)
    if (std::abs(v) > 2147483647.0) r.failAt(line, "coordIndex entry out of range");
    indices.push_back({static_cast<long long>(v), line});
  }
  r.expectSymbol('}');
  r.expectSymbol('}');
  if (!r.atEnd()) r.fail("unexpected text after the Shape");

  const std::vector<double>& xyz = coord.values;
  const std::vector<double>& nxyz = normal.values;
  const std::vector<double>& uv = texCoord.values;
  if (xyz.size() % 3 != 0 || xyz.empty()) r.failAt(coord.line, "Coordinate point needs x y z triples");
  const size_t n = xyz.size() / 3;
  if (nxyz.size() != xyz.size()) r.failAt(normal.line, "Normal vector needs one x y z per coordinate");
  if (uv.size() != n * 2) r.failAt(texCoord.line, "TextureCoordinate point needs one u v per coordinate");
  hair.mesh.vertices.resize(n);
  for (size_t i = 0; i < n; ++i) {
    Vertex& v = hair.mesh.vertices[i];
    v.position = {float(xyz[3 * i]), float(xyz[3 * i + 1]), float(xyz[3 * i + 2])};
    v.normal = {float(nxyz[3 * i]), float(nxyz[3 * i + 1]), float(nxyz[3 * i + 2])};
    v.uv = {float(uv[2 * i]), 1.0f - float(uv[2 * i + 1])};
  }
  for (size_t k = 0; k < indices.size(); k += 4) {
    if (k + 3 >= indices.size() || indices[k + 3].first != -1)
      r.failAt(indices[std::min(k + 3, indices.size() - 1)].second,
               "coordIndex must hold triangles: three indices then -1");
    for (size_t j = 0; j < 3; ++j) {
      const auto [value, line] = indices[k + j];
      if (value < 0 || value >= static_cast<long long>(n))
        r.failAt(line, "coordIndex " + std::to_string(value) + " is out of range (" + std::to_string(n) + " points)");
    }
    // Stored clockwise (ccw FALSE): back to counter-clockwise.
    hair.mesh.indices.insert(hair.mesh.indices.end(), {uint32_t(indices[k].first), uint32_t(indices[k + 2].first),
                                                       uint32_t(indices[k + 1].first)});
  }
  if (hair.mesh.indices.empty()) r.fail("coordIndex holds no triangle");
  return hair;
}

VrmlHair readHairVrml(const std::filesystem::path& path) {
  return parseHairVrml(readTextFile(path.string()), path.string());
}

}  // namespace facestyler
