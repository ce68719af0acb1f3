#include "hair/vrml.h"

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
  expectNode(r, "coord", "Coordinate");
  r.expectWord("point");
  const int coordLine = r.peek().line;
  const std::vector<double> coords = readNumberList(r);
  r.expectSymbol('}');
  r.expectWord("normalPerVertex");
  r.expectWord("TRUE");
  expectNode(r, "normal", "Normal");
  r.expectWord("vector");
  const int normalLine = r.peek().line;
  const std::vector<double> normals = readNumberList(r);
  r.expectSymbol('}');
  expectNode(r, "texCoord", "TextureCoordinate");
  r.expectWord("point");
  const int uvLine = r.peek().line;
  const std::vector<double> uvs = readNumberList(r);
  r.expectSymbol('}');
  r.expectWord("coordIndex");
  r.expectSymbol('[');
  std::vector<std::pair<long long, int>> indices;  // value, line
  while (!r.acceptSymbol(']')) {
    if (r.acceptSymbol(',')) continue;
    if (r.atEnd()) r.fail("coordIndex is not closed with ']'");
    const int line = r.peek().line;
    const double v = r.expectNumber();
    if (v != std::floor(v)) r.failAt(line, "coordIndex entries must be integers");
    indices.push_back({static_cast<long long>(v), line});
  }
  r.expectSymbol('}');
  r.expectSymbol('}');
  if (!r.atEnd()) r.fail("unexpected text after the Shape");

  if (coords.size() % 3 != 0 || coords.empty()) r.failAt(coordLine, "Coordinate point needs x y z triples");
  const size_t n = coords.size() / 3;
  if (normals.size() != coords.size()) r.failAt(normalLine, "Normal vector needs one x y z per coordinate");
  if (uvs.size() != n * 2) r.failAt(uvLine, "TextureCoordinate point needs one u v per coordinate");
  hair.mesh.vertices.resize(n);
  for (size_t i = 0; i < n; ++i) {
    Vertex& v = hair.mesh.vertices[i];
    v.position = {float(coords[3 * i]), float(coords[3 * i + 1]), float(coords[3 * i + 2])};
    v.normal = {float(normals[3 * i]), float(normals[3 * i + 1]), float(normals[3 * i + 2])};
    v.uv = {float(uvs[2 * i]), 1.0f - float(uvs[2 * i + 1])};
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
    hair.mesh.indices.insert(hair.mesh.indices.end(),
                             {uint32_t(indices[k].first), uint32_t(indices[k + 2].first), uint32_t(indices[k + 1].first)});
  }
  if (hair.mesh.indices.empty()) r.fail("coordIndex holds no triangle");
  return hair;
}

VrmlHair readHairVrml(const std::filesystem::path& path) {
  return parseHairVrml(readTextFile(path.string()), path.string());
}

}  // namespace facestyler
