#include "core/atomic_file.h"
#include "core/error.h"
#include "core/quote.h"
#include "project/project.h"
#include "project/text_reader.h"

#include <cctype>
#include <cstdio>
#include <sstream>

namespace facestyler {

FdpFile parseFdpFile(std::string_view text, const std::string& fileName) {
  FdpFile file;
  std::istringstream in{std::string(text)};
  std::string line;
  int lineNo = 0;
  bool header = false;
  auto fail = [&](const std::string& what) {
    throw Error(ErrorKind::Format, fileName + ":" + std::to_string(lineNo) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++lineNo;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    // An FDP line has at most 6 fields: a longer one is refused before it is tokenized.
    size_t fields = 0;
    for (size_t i = 0; i < line.size() && fields <= 8;) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      if (i < line.size()) ++fields;
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    }
    if (fields > 8) fail("more than 8 fields on one line (an FDP line is 'id x y z [u v]')");
    TextReader r(line, fileName, '#', "");
    if (r.atEnd()) continue;
    if (!header) {
      if (r.peek().text != "FDP") fail("expected the header 'FDP 1.0'");
      r.next();
      if (r.peek().text != "1.0") fail("unsupported FDP file version " + quoteInput(r.peek().text));
      r.next();
      if (!r.atEnd()) fail("unexpected text after the header");
      header = true;
      continue;
    }
    const Token idToken = r.next();
    const auto id = parseFdpId(idToken.text);
    if (!id) fail("unknown feature point " + quoteInput(idToken.text));
    std::vector<double> values;
    while (!r.atEnd()) {
      const Token t = r.next();
      if (t.kind != Token::Number)
        fail("feature point " + idToken.text + ": " + quoteInput(t.text) + " is not a number");
      values.push_back(t.number);
    }
    if (values.size() != 3 && values.size() != 5)
      fail("feature point " + idToken.text + ": expected x y z [u v], found " + std::to_string(values.size()) +
           " numbers");
    auto& slot = file.points[*id];
    if (slot) fail("feature point " + idToken.text + " appears twice");
    slot = glm::vec3(float(values[0]), float(values[1]), float(values[2]));
    if (auto i = faceFdpIndex(*id)) file.faceLine[*i] = lineNo;
    if (values.size() == 5) {
      const glm::vec2 uv{float(values[3]), float(values[4])};
      if (auto i = faceFdpIndex(*id)) file.faceUv[*i] = uv;
      else
        file.hairUv[*hairPointIndex(*id)] = uv;
    }
  }
  if (!header)
    throw Error(ErrorKind::Format, fileName + ":" + std::to_string(std::max(lineNo, 1)) +
                                       ": the file ends before its 'FDP 1.0' header (empty FDP file)");
  return file;
}

FdpFile readFdpFile(const std::filesystem::path& path) {
  return parseFdpFile(readTextFile(path.string()), path.string());
}

std::string formatFdpFile(const FdpFile& file) {
  std::string s =
      "# Face Styler feature points: id x y z [u v]\n"
      "# Model space in metres (y up, the face looking along +z, the person's left on +x).\n"
      "# u v: texture coordinate in the face map (groups 2-11) or the hair map (20-26).\n"
      "FDP 1.0\n";
  char buf[160];
  auto line = [&](FdpId id, const std::optional<glm::vec3>& p, const std::optional<glm::vec2>& uv) {
    if (!p) return;
    if (uv)
      std::snprintf(buf, sizeof buf, "%s %.9g %.9g %.9g %.9g %.9g\n", toString(id).c_str(), p->x, p->y, p->z, uv->x,
                    uv->y);
    else
      std::snprintf(buf, sizeof buf, "%s %.9g %.9g %.9g\n", toString(id).c_str(), p->x, p->y, p->z);
    s += buf;
  };
  for (size_t i = 0; i < kFaceFdpCount; ++i) line(faceFdps()[i].id, file.points.face[i], file.faceUv[i]);
  for (size_t i = 0; i < kHairPointCount; ++i) line(hairPoints()[i], file.points.hair[i], file.hairUv[i]);
  return s;
}

void writeFdpFile(const std::filesystem::path& path, const FdpFile& file) {
  writeFileAtomically(path, formatFdpFile(file));
}

}  // namespace facestyler
