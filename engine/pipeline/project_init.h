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

// The thresholds init decides by, named in one place.
struct InitThresholds {
  // A side view's alignment refined on the real mask is kept only as a small
  // correction of the first (a large one means the rough mask misled it):
  // moved less than share x the first move + pixels, scaled less than share x
  // the first scaling + slack.
  float refineShiftShare = 0.25f, refineShiftPixels = 4.0f;
  float refineScaleShare = 0.25f, refineScaleSlack = 0.02f;
  // A profile's outline moves the hair where it decides at least this many of the 37 directions.
  int minProfileHairDirections = 6;
};

struct InitRequest {
  std::filesystem::path front;
  std::optional<std::filesystem::path> left, right;
  std::filesystem::path output;    // the project file (.fsp)
  std::optional<int> face;         // which face of a group photo (1 = leftmost); default the largest
  std::optional<float> focal35mm;  // the front camera's focal length, 35 mm equivalent (default: EXIF)
  bool orthographic = false;       // ignore EXIF: orthographic views (the thesis's)
  bool segment = true;             // write a person mask per view
  InitThresholds thresholds;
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
