#include "head/semantics_file.h"

#include "core/error.h"
#include "project/text_reader.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace facestyler {
namespace {

glm::vec3 vec3Of(const nlohmann::json& j, const std::string& file, const std::string& what) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
    throwFileError(ErrorKind::Format, file, what + " must be [x, y, z]");
  glm::vec3 v;
  for (int i = 0; i < 3; ++i) {
    const double d = j[size_t(i)].get<double>();
    // (a double beyond float's range would not convert: undefined behaviour)
    if (!std::isfinite(d) || std::abs(d) > 1e30) throwFileError(ErrorKind::Format, file, what + " is not a finite coordinate");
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
  } catch (const nlohmann::json::exception& e) {
    throwFileError(ErrorKind::Format, fileName, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object() || j.value("format", "") != "facestyler-head-semantics" || j.value("version", 0) != 1)
    throwFileError(ErrorKind::Format, fileName, "expected \"format\": \"facestyler-head-semantics\", \"version\": 1");
  if (!j.contains("fdp") || !j["fdp"].is_object()) throwFileError(ErrorKind::Format, fileName, "no \"fdp\" object");
  HeadSemantics s;
  const nlohmann::json& fdp = j["fdp"];
  for (size_t i = 0; i < kFaceFdpCount; ++i) {
    const std::string id = toString(faceFdps()[i].id);
    if (!fdp.contains(id)) throwFileError(ErrorKind::Format, fileName, "feature point " + id + " is missing");
    s.fdp[i] = vec3Of(fdp[id], fileName, "feature point " + id);
  }
  if (j.contains("eye_centers")) {
    const nlohmann::json& e = j["eye_centers"];
    if (!e.is_object() || !e.contains("left") || !e.contains("right"))
      throwFileError(ErrorKind::Format, fileName, "\"eye_centers\" must be { \"left\": [x, y, z], \"right\": [x, y, z] }");
    s.eyeCenters = HeadSemantics::EyeCenters{vec3Of(e["left"], fileName, "eye_centers.left"),
                                             vec3Of(e["right"], fileName, "eye_centers.right")};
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
