// Automatic FDP placement on a front photograph: dlib's frontal face detector
// and its 68-point shape predictor (iBUG 300-W landmarks; the model in
// Debian's libdlib-data, trained on data for non-commercial use).
#pragma once

#include "image/image.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

namespace facestyler {

inline constexpr std::string_view kDlibPredictorPath = "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";

struct FaceLandmarks {
  std::array<glm::vec2, 68> points{};  // image pixels (x right, y down)
  glm::vec4 box{0.0f};                 // detected face: left, top, right, bottom
  int face = 1, faces = 1;             // which face (numbered left to right from 1) of how many
};

// Starts loading the landmark model in the background (it takes most of a
// second); detectFaceLandmarks with the same path then waits for it.
void preloadLandmarkModel(const std::filesystem::path& predictor = kDlibPredictorPath);

// Faces are numbered left to right from 1. With several faces, `face` picks
// one; without it the largest is taken (`face`/`faces` in the result say which).
// Throws Error(InvalidInput) naming `photoName` when no face is found or `face`
// is out of range, Error(Io) when the predictor file is missing.
FaceLandmarks detectFaceLandmarks(const Image8& photo, const std::string& photoName, std::optional<int> face = {},
                                  const std::filesystem::path& predictor = kDlibPredictorPath);

// Per-frame use (video tracking): the detector and the landmark model held
// once, on 8-bit grey images. Not to be shared between threads.
struct GreyImage {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // row-major, top row first
};
GreyImage greyImage(const Image8& image);  // luma (Rec. 601 weights)

struct DetectedFace {
  glm::vec4 box{0.0f};  // left, top, right, bottom, pixels
  double confidence = 0.0;
};

class LandmarkModel {
public:
  // Loads the model (or takes the preloaded one). Throws as detectFaceLandmarks does.
  explicit LandmarkModel(const std::filesystem::path& predictor = kDlibPredictorPath);
  ~LandmarkModel();
  LandmarkModel(const LandmarkModel&) = delete;
  LandmarkModel& operator=(const LandmarkModel&) = delete;

  // Faces in `image` (or in `region` of it: left, top, right, bottom), left to
  // right; `upsample` doubles the image first for small faces.
  std::vector<DetectedFace> detect(const GreyImage& image, std::optional<glm::vec4> region = {}, bool upsample = false);
  // The 68 landmarks of the face in `box`.
  std::array<glm::vec2, 68> landmarks(const GreyImage& image, const glm::vec4& box) const;

private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace facestyler
