#include "project/semantics_file.h"

#include "core/error.h"
#include "project/text_reader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace facestyler {
namespace {

// "file:LINE" of a key's first appearance in the text (JSON values carry no
// positions; a key such as "9.3" appears once in a well-formed file), else of
// line 1: every rejection names a line, as in every other text format.
std::string lineOf(std::string_view text, const std::string& fileName, const std::string& key) {
  const size_t at = text.find("\"" + key + "\"");
  const long line = at == std::string_view::npos ? 1 : 1 + std::count(text.begin(), text.begin() + long(at), '\n');
  return fileName + ":" + std::to_string(line);
}

// The point at `key` of `j`; an error names the line where `key` appears
// (found only then: the common case reads no text twice).
glm::vec3 vec3Of(const nlohmann::json& j, std::string_view text, const std::string& fileName, const std::string& key,
                 const std::string& what) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
    throwFileError(ErrorKind::Format, lineOf(text, fileName, key), what + " must be [x, y, z]");
  glm::vec3 v;
  for (int i = 0; i < 3; ++i) {
    const double d = j[size_t(i)].get<double>();
    // (a double beyond float's range would not convert: undefined behaviour)
    if (!std::isfinite(d) || std::abs(d) > 1e30)
      throwFileError(ErrorKind::Format, lineOf(text, fileName, key), what + " is not a finite coordinate");
    v[i] = float(d);
  }
  return v;
}

nlohmann::json jsonOf(const glm::vec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }

}  // namespace

HeadSemantics parseSemantics(std::string_view text, const std::string& fileName) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // "file:LINE: ..." as for every text format: the line of the byte where parsing stopped.
    const size_t at = std::min<size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    const long line = 1 + std::count(text.begin(), text.begin() + long(at), '\n');
    throwFileError(ErrorKind::Format, fileName + ":" + std::to_string(line),
                   std::string("not valid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {
    throwFileError(ErrorKind::Format, fileName, std::string("not valid JSON: ") + e.what());
  }
  const auto isString = [&](const char* key, const char* value) {
    return j.contains(key) && j[key].is_string() && j[key].get<std::string>() == value;
  };
  if (!j.is_object() || !isString("format", "facestyler-head-semantics") || !j.contains("version") ||
      !j["version"].is_number_integer() || j["version"].get<long long>() != 1)
    throwFileError(ErrorKind::Format, lineOf(text, fileName, "format"),
                   "expected \"format\": \"facestyler-head-semantics\", \"version\": 1");
  if (!j.contains("fdp") || !j["fdp"].is_object())
    throwFileError(ErrorKind::Format, lineOf(text, fileName, "fdp"), "no \"fdp\" object");
  HeadSemantics s;
  const nlohmann::json& fdp = j["fdp"];
  for (size_t i = 0; i < kFaceFdpCount; ++i) {
    const std::string id = toString(faceFdps()[i].id);
    if (!fdp.contains(id))
      throwFileError(ErrorKind::Format, lineOf(text, fileName, "fdp"), "feature point " + id + " is missing");
    s.fdp[i] = vec3Of(fdp[id], text, fileName, id, "feature point " + id);
  }
  if (j.contains("eye_centers")) {
    const nlohmann::json& e = j["eye_centers"];
    if (!e.is_object() || !e.contains("left") || !e.contains("right"))
      throwFileError(ErrorKind::Format, lineOf(text, fileName, "eye_centers"),
                     "\"eye_centers\" must be { \"left\": [x, y, z], \"right\": [x, y, z] }");
    s.eyeCenters = HeadSemantics::EyeCenters{vec3Of(e["left"], text, fileName, "eye_centers", "eye_centers.left"),
                                             vec3Of(e["right"], text, fileName, "eye_centers", "eye_centers.right")};
  }
  return s;
}

HeadSemantics readSemantics(const std::filesystem::path& path) {
  const std::string name = path.string();
  return parseSemantics(readTextFile(name, 16u << 20), name);
}

std::string formatSemantics(const HeadSemantics& semantics) {
  nlohmann::json j;
  j["format"] = "facestyler-head-semantics";
  j["version"] = 1;
  for (size_t i = 0; i < kFaceFdpCount; ++i) j["fdp"][toString(faceFdps()[i].id)] = jsonOf(semantics.fdp[i]);
  if (semantics.eyeCenters)
    j["eye_centers"] = {{"left", jsonOf(semantics.eyeCenters->left)}, {"right", jsonOf(semantics.eyeCenters->right)}};
  return j.dump(1) + "\n";
}

}  // namespace facestyler
