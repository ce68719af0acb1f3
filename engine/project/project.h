// The Face Styler project (.fsp, thesis Appendix C) and the FDP file it points
// to. A project holds any number of views: a photograph, where its camera was,
// and how the image is aligned to the head.
#pragma once

#include "fdp/feature_point_set.h"

#include <glm/glm.hpp>

#include <filesystem>
#include <optional>
#include <cstdint>
#include <span>
#include <string_view>
#include <string>
#include <vector>

namespace facestyler {

// What a view is for. The front view is the one every stage means by "the
// front" (the iris, the person's colours, the light the head is lit with,
// the outline the hair and skull are fitted to); left and right are the
// profiles the side views are aligned from; anything else is extra.
enum class ViewRole : std::uint8_t { Front, Left, Right, Extra };
const char* toString(ViewRole role);                         // "front", "left", "right", "extra"
std::optional<ViewRole> viewRoleFromName(std::string_view);  // the same names

struct View {
  std::string name;
  // Recorded in the project (`role = "front"`); none in a thesis project:
  // then viewRole() infers it from the camera.
  std::optional<ViewRole> role;
  glm::vec3 cameraPos{0.0f, 0.0f, 1.0f};  // direction from the head towards the camera
  glm::vec3 pan{0.0f};                    // editor camera translation (kept, not used by the bake)
  glm::vec3 zoom{1.0f};                   // editor camera scale (kept, not used by the bake)
  std::string fdp;                        // the FDP file, shared between views
  std::optional<std::string> image;       // photograph; a view without one only guides editing
  glm::vec2 imageTranslate{0.0f};         // model units, in the image plane
  glm::vec2 imageScale{1.0f};             // model units per image height
  float imageRotate = 0.0f;               // degrees, anticlockwise
  // Which pixels of the photograph are the person (grey image of the photo's
  // size: 0 background, 255 person); none = every pixel may be used.
  std::optional<std::string> mask;
  // Perspective camera: focal length in image heights (focal length in pixels /
  // image height); none = orthographic (the thesis's projection).
  std::optional<float> focalLength;
  // The project lines that named fdp, image and mask (0: not read from a file),
  // for errors about those files. Where a view was read, not what it is: never
  // part of a comparison.
  struct Lines {
    int fdp = 0, image = 0, mask = 0;
    bool operator==(const Lines&) const { return true; }
  } lines;
  bool operator==(const View&) const = default;
};

struct Project {
  std::vector<View> views;
  bool operator==(const Project&) const = default;
};

// The role of views[i]: recorded, else inferred — unless a view is recorded as
// the front, the front is the view with no recorded role whose camera looks
// most straight at the face (direction nearest +z, the first of equals; of
// all views when every one has a role but none is the front); a camera mostly along +x or
// -x is the left or right; the rest are extra. One definition for `init`, the
// bake and the editor.
ViewRole viewRole(std::span<const View> views, size_t i);
// The front view's index (views must not be empty).
size_t frontViewIndex(std::span<const View> views);

// Thesis Appendix C: "FaceStyler 1.0", then View "name" = { key = value ... }.
// Throws Error(Format) naming file and line.
Project readFsp(const std::filesystem::path& path);
Project parseFsp(std::string_view text, const std::string& fileName);
std::string formatFsp(const Project& project);
void writeFsp(const std::filesystem::path& path, const Project& project);

// Resolves a path written in a project relative to the project file.
std::filesystem::path resolveProjectPath(const std::filesystem::path& projectFile, const std::string& path);
// The same, for a file the project must name that exists: when it does not,
// Error(Io) "PROJECT:LINE: KEY "PATH" names no file (RESOLVED)", so the
// message leads to the line to correct (`line` 0: the project without a line).
std::filesystem::path requireProjectFile(const std::filesystem::path& projectFile, const std::string& path,
                                         std::string_view key, int line);

// FDP file: "FDP 1.0", then one line per point: id x y z [u v].
struct FdpFile {
  FeaturePointSet points;
  std::array<std::optional<glm::vec2>, kFaceFdpCount> faceUv{};
  std::array<std::optional<glm::vec2>, kHairPointCount> hairUv{};
  std::array<int, kFaceFdpCount> faceLine{};  // the line each face point was read from (0: none)
};
FdpFile readFdpFile(const std::filesystem::path& path);
FdpFile parseFdpFile(std::string_view text, const std::string& fileName);
std::string formatFdpFile(const FdpFile& file);
void writeFdpFile(const std::filesystem::path& path, const FdpFile& file);

}  // namespace facestyler
