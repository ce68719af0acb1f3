#include "core/atomic_file.h"
#include "core/error.h"
#include "core/quote.h"
#include "core/version.h"
#include "project/project.h"
#include "project/text_reader.h"

#include <cmath>
#include <cstdio>
#include <set>

namespace facestyler {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

glm::vec3 readVec3(TextReader& r) {
  r.expectSymbol('{');
  glm::vec3 v;
  for (int i = 0; i < 3; ++i) v[i] = float(r.expectNumber());
  r.expectSymbol('}');
  return v;
}

glm::vec2 readVec2(TextReader& r) {
  r.expectSymbol('{');
  glm::vec2 v;
  for (int i = 0; i < 2; ++i) v[i] = float(r.expectNumber());
  r.expectSymbol('}');
  return v;
}

}  // namespace

Project parseFsp(std::string_view text, const std::string& fileName) {
  TextReader r(text, fileName);
  r.expectWord("FaceStyler");
  const Token version = r.next();
  if (version.kind != Token::Number || version.text != "1.0")
    r.failAt(version.line, "unsupported FaceStyler version " + quoteInput(version.text) + " (expected 1.0)");
  Project project;
  std::set<std::string> names;
  while (!r.atEnd()) {
    r.expectWord("View");
    const int line = r.peek().line;
    View view;
    view.name = r.expectString();
    if (view.name.empty()) r.failAt(line, "view name is empty");
    if (!names.insert(view.name).second) r.failAt(line, "duplicate view \"" + view.name + "\"");
    r.expectSymbol('=');
    r.expectSymbol('{');
    std::set<std::string> seen;
    while (!r.acceptSymbol('}')) {
      if (r.atEnd()) r.fail("view \"" + view.name + "\" is not closed with '}'");
      const int keyLine = r.peek().line;
      const std::string key = r.expectWord();
      if (!seen.insert(key).second) r.failAt(keyLine, "duplicate key " + quoteInput(key));
      r.expectSymbol('=');
      if (key == "cameraPos") view.cameraPos = readVec3(r);
      else if (key == "pan")
        view.pan = readVec3(r);
      else if (key == "zoom")
        view.zoom = readVec3(r);
      else if (key == "fdp") {
        view.fdp = r.expectString();
        view.lines.fdp = keyLine;
      } else if (key == "image") {
        view.image = r.expectString();
        view.lines.image = keyLine;
      } else if (key == "imageTranslate")
        view.imageTranslate = readVec2(r);
      else if (key == "imageScale")
        view.imageScale = readVec2(r);
      else if (key == "imageRotate")
        view.imageRotate = float(r.expectNumber());
      else if (key == "mask") {
        view.mask = r.expectString();
        view.lines.mask = keyLine;
      } else if (key == "role") {
        const std::string role = r.expectString();
        view.role = viewRoleFromName(role);
        if (!view.role)
          r.failAt(keyLine,
                   "view \"" + view.name + "\": role " + quoteInput(role) + " is not one of front, left, right, extra");
        if (view.role == ViewRole::Front)
          for (const View& other : project.views)
            if (other.role == ViewRole::Front)
              r.failAt(keyLine,
                       "view \"" + view.name + "\": a second front view (\"" + other.name + "\" is the front)");
      } else if (key == "focalLength") {
        const double f = r.expectNumber();
        if (!(f > 0.0) || !std::isfinite(f))
          r.failAt(keyLine, "view \"" + view.name + "\": focalLength must be a positive number of image heights");
        view.focalLength = float(f);
      } else
        r.failAt(keyLine, "unknown view key " + quoteInput(key));
    }
    if (glm::length(view.cameraPos) <= 0.0f) r.failAt(line, "view \"" + view.name + "\": cameraPos must not be zero");
    if (view.imageScale.x == 0.0f || view.imageScale.y == 0.0f)
      r.failAt(line, "view \"" + view.name + "\": imageScale must not be zero");
    if (!seen.count("fdp")) r.failAt(line, "view \"" + view.name + "\" has no fdp file");
    if (!view.image && (view.mask || view.focalLength))
      r.failAt(line, "view \"" + view.name + "\": " + (view.mask ? "a mask" : "a focalLength") +
                         " belongs to a photograph, and the view has no image");
    project.views.push_back(std::move(view));
  }
  if (project.views.empty()) r.fail("project has no views");
  return project;
}

Project readFsp(const std::filesystem::path& path) { return parseFsp(readTextFile(path.string()), path.string()); }

std::string formatFsp(const Project& project) {
  auto v3 = [](const glm::vec3& v) { return "{ " + num(v.x) + " " + num(v.y) + " " + num(v.z) + " }"; };
  auto v2 = [](const glm::vec2& v) { return "{ " + num(v.x) + " " + num(v.y) + " }"; };
  std::string s = "# Face Styler project (thesis Appendix C), written by Face Styler " + std::string(kVersion) +
                  "\nFaceStyler 1.0\n";
  for (const View& v : project.views) {
    s += "\nView \"" + v.name + "\" =\n{\n";
    if (v.role) s += std::string("  role = \"") + toString(*v.role) + "\"\n";
    s += "  cameraPos = " + v3(v.cameraPos) + "\n";
    s += "  pan = " + v3(v.pan) + "\n";
    s += "  zoom = " + v3(v.zoom) + "\n";
    s += "  fdp = \"" + v.fdp + "\"\n";
    if (v.image) {
      s += "  image = \"" + *v.image + "\"\n";
      s += "  imageTranslate = " + v2(v.imageTranslate) + "\n";
      s += "  imageScale = " + v2(v.imageScale) + "\n";
      s += "  imageRotate = " + num(v.imageRotate) + "\n";
      if (v.mask) s += "  mask = \"" + *v.mask + "\"\n";
      if (v.focalLength) s += "  focalLength = " + num(*v.focalLength) + "\n";
    } else if (v.imageTranslate != glm::vec2(0.0f) || v.imageScale != glm::vec2(1.0f) || v.imageRotate != 0.0f) {
      s += "  imageTranslate = " + v2(v.imageTranslate) + "\n";
      s += "  imageScale = " + v2(v.imageScale) + "\n";
      s += "  imageRotate = " + num(v.imageRotate) + "\n";
    }
    s += "}\n";
  }
  return s;
}

void writeFsp(const std::filesystem::path& path, const Project& project) {
  for (const View& v : project.views)
    if (v.name.find('"') != std::string::npos || v.fdp.find('"') != std::string::npos ||
        (v.image && v.image->find('"') != std::string::npos) || (v.mask && v.mask->find('"') != std::string::npos))
      throwFileError(ErrorKind::InvalidInput, path.string(), "names and paths must not contain '\"'");
  writeFileAtomically(path, formatFsp(project));
}

const char* toString(ViewRole role) {
  static constexpr const char* kNames[] = {"front", "left", "right", "extra"};  // in ViewRole's order
  return kNames[static_cast<size_t>(role)];
}

std::optional<ViewRole> viewRoleFromName(std::string_view name) {
  for (const ViewRole r : {ViewRole::Front, ViewRole::Left, ViewRole::Right, ViewRole::Extra})
    if (name == toString(r)) return r;
  return std::nullopt;
}

size_t frontViewIndex(std::span<const View> views) {
  for (size_t i = 0; i < views.size(); ++i)
    if (views[i].role == ViewRole::Front) return i;
  // None recorded: the camera nearest +z of the views with no recorded role
  // (of all views when every one has a role: a project always has a front).
  const auto nearest = [&](bool unrecordedOnly) {
    std::optional<size_t> front;
    for (size_t i = 0; i < views.size(); ++i)
      if ((!unrecordedOnly || !views[i].role) &&
          (!front || glm::normalize(views[i].cameraPos).z > glm::normalize(views[*front].cameraPos).z))
        front = i;
    return front;
  };
  return nearest(true).value_or(nearest(false).value_or(0));
}

ViewRole viewRole(std::span<const View> views, size_t i) {
  if (i == frontViewIndex(views)) return ViewRole::Front;  // what every stage takes as the front
  if (views[i].role) return *views[i].role;
  const glm::vec3 d = glm::normalize(views[i].cameraPos);
  if (std::abs(d.x) > std::max(std::abs(d.y), std::abs(d.z))) return d.x > 0.0f ? ViewRole::Left : ViewRole::Right;
  return ViewRole::Extra;
}

std::filesystem::path resolveProjectPath(const std::filesystem::path& projectFile, const std::string& path) {
  const std::filesystem::path p(path);
  return p.is_absolute() ? p : projectFile.parent_path() / p;
}

std::filesystem::path requireProjectFile(const std::filesystem::path& projectFile, const std::string& path,
                                         std::string_view key, int line) {
  std::filesystem::path resolved = resolveProjectPath(projectFile, path);
  std::error_code ec;
  if (!std::filesystem::exists(resolved, ec))
    throw Error(ErrorKind::Io, projectFile.string() + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                                   std::string(key) + " " + quoteInput(path, '"') + " names no file (" +
                                   resolved.string() + ")");
  return resolved;
}

}  // namespace facestyler
