// facestyler init as a library call: photographs -> a project. Finds the face
// (dlib), solves the head's pose and the camera from its landmarks, places the
// FDPs, segments every photograph into a person mask, fits the skull inside
// and the hair onto the person's outline, and writes the project (.fsp), its
// FDP file and the masks beside it (each atomically).
#pragma once

#include "head/generic_head.h"
#include "project/project.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace facestyler {

struct InitRequest {
  std::filesystem::path front;
  std::optional<std::filesystem::path> left, right;
  std::filesystem::path output;         // the project file (.fsp)
  std::optional<int> face;              // which face of a group photo (1 = leftmost); default the largest
  std::optional<float> focal35mm;       // the front camera's focal length, 35 mm equivalent (default: EXIF)
  bool orthographic = false;            // ignore EXIF: orthographic views (the thesis's)
  bool segment = true;                  // write a person mask per view
};

struct InitReport {
  std::vector<std::string> lines;     // what was found and done, one line each
  std::vector<std::string> warnings;  // what was left out (a view without a mask)
  Project project;
  std::filesystem::path fdp;
};

// Throws Error naming the photograph (no face, a pose no fit explains, a profile as the front).
InitReport initProject(const GenericHead& generic, const InitRequest& request);

}  // namespace facestyler
