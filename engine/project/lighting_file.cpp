#include "project/lighting_file.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/quote.h"
#include "project/text_reader.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace facestyler {

ShLight ShLight::flat() {
  ShLight l;
  l.c[0] = glm::vec3(1.0f / 0.282095f);  // Y00 (shaders/include/sh_light.h) is the constant 0.282095
  return l;
}

bool ShLight::finite() const {
  for (const glm::vec3& v : c)
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return false;
  return true;
}

std::string formatLighting(const LightingFile& lighting) {
  std::ostringstream os;
  os << "# Face Styler lighting: each photograph's light as second-order spherical harmonics.\n"
        "# Per channel E(n) = sum_k c_k Y_k(n) over the real SH basis (Y00, Y1-1, Y10, Y11, Y2-2,\n"
        "# Y2-1, Y20, Y21, Y22), n a unit normal in the head's model space (y up, face towards +z).\n"
        "# albedo.png x E(normal) is the photograph's shading; E averages 1 over the fitted skin.\n"
        "# The first view's light is the one renderers use (the photo light).\n"
        "facestyler-lighting 1\n";
  char buf[64];
  for (const ViewLighting& v : lighting.views) {
    os << "view " << (v.view.empty() ? std::string("photo") : v.view) << (v.delit ? " delit" : " not-delit")
       << " samples " << v.samples;
    std::snprintf(buf, sizeof buf, " residual %.5g\n", double(v.residual));
    os << buf;
    for (int ch = 0; ch < 3; ++ch) {
      os << "rgb"[ch];
      for (const glm::vec3& c : v.light.c) {
        std::snprintf(buf, sizeof buf, " %.7g", double(c[ch]));
        os << buf;
      }
      os << '\n';
    }
  }
  return os.str();
}

void writeLighting(const std::filesystem::path& path, const LightingFile& lighting) {
  writeFileAtomically(path, formatLighting(lighting));
}

LightingFile parseLighting(std::string_view text, const std::string& fileName) {
  // Small by construction: a view is 4 lines of at most 10 fields.
  TextReader r(text, fileName, '#', "", 100'000);
  if (r.atEnd()) r.fail("empty lighting file (expected 'facestyler-lighting 1')");
  if (r.peek().text != "facestyler-lighting") r.fail("expected the header 'facestyler-lighting 1'");
  r.next();
  if (r.peek().text != "1") r.fail("unsupported lighting file version " + quoteInput(r.peek().text));
  r.next();
  LightingFile file;
  while (!r.atEnd()) {
    const int line = r.peek().line;
    if (r.peek().text != "view")
      r.fail("expected 'view NAME delit|not-delit samples N residual R', found " + quoteInput(r.peek().text));
    r.next();
    ViewLighting v;
    const Token name = r.next();
    if (name.kind != Token::Word || name.line != line) r.failAt(line, "a view needs a name");
    v.view = name.text;
    const Token state = r.next();
    if (state.line != line || (state.text != "delit" && state.text != "not-delit"))
      r.failAt(line, "expected 'delit' or 'not-delit' after the view's name");
    v.delit = state.text == "delit";
    for (const char* key : {"samples", "residual"}) {
      const Token k = r.next();
      if (k.line != line || k.text != key) r.failAt(line, std::string("expected '") + key + " NUMBER'");
      const Token n = r.next();
      if (n.line != line || n.kind != Token::Number || n.number < 0.0 || !std::isfinite(n.number))
        r.failAt(line, std::string(key) + " must be a non-negative number");
      if (key[0] == 's') {
        if (n.number != std::floor(n.number) || n.number > 1e12) r.failAt(line, "samples must be a whole number");
        v.samples = size_t(n.number);
      } else {
        v.residual = float(n.number);
      }
    }
    if (!r.atEnd() && r.peek().line == line)
      r.fail("unexpected " + quoteInput(r.peek().text) + " after the view's line");
    for (int ch = 0; ch < 3; ++ch) {
      const char want[2] = {"rgb"[ch], 0};
      const Token label = r.next();
      if (label.kind == Token::End) r.failAt(line, "view " + v.view + ": the file ends before its '" + want + "' line");
      if (label.text != want) r.failAt(label.line, std::string("expected the '") + want + "' line of view " + v.view);
      for (size_t k = 0; k < 9; ++k) {
        const Token n = r.next();
        if (n.line != label.line || n.kind != Token::Number)
          r.failAt(label.line, std::string("the '") + want + "' line needs 9 numbers, found " + std::to_string(k));
        if (std::abs(n.number) > 1e6)
          r.failAt(label.line, "coefficient " + excerptOf(n.text) + " is out of range (|c| <= 1e6)");
        v.light.c[k][ch] = float(n.number);
      }
      if (!r.atEnd() && r.peek().line == label.line)
        r.fail(std::string("more than 9 numbers on the '") + want + "' line");
    }
    file.views.push_back(std::move(v));
  }
  if (file.views.empty()) r.fail("no view in the lighting file");
  return file;
}

LightingFile readLighting(const std::filesystem::path& path) {
  return parseLighting(readTextFile(path.string(), 1u << 20), path.string());
}

}  // namespace facestyler
