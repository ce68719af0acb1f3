// How a view's photograph lies over the head (thesis 4.3.1): the view matrix
// V = O T S R C maps image coordinates to model space, and its inverse gives
// each vertex its texture coordinate in that photograph (orthographic).
//   C: image (u, v) in [0, 1] (v down) -> centred units, image height = 1
//   R: the image rotation (degrees, anticlockwise)
//   S: the image scale (model units per image height)
//   T: the image translation (model units)
//   O: orientation, billboarding the image plane towards the camera position
#pragma once

#include "project/project.h"

#include <glm/glm.hpp>

namespace facestyler {

struct ViewProjection {
  glm::mat4 modelFromImage{1.0f};  // V
  glm::mat4 imageFromModel{1.0f};  // V^-1: (u, v, depth towards the camera, 1)
  glm::vec3 forward{0, 0, 1};      // unit direction towards the camera
  glm::vec3 right{1, 0, 0}, up{0, 1, 0};

  glm::vec2 textureCoordinate(const glm::vec3& p) const { return glm::vec2(imageFromModel * glm::vec4(p, 1.0f)); }
  float depth(const glm::vec3& p) const { return (imageFromModel * glm::vec4(p, 1.0f)).z; }
  // Clip space of this view's depth map for points within `radius` of `center`
  // (nearer the camera = smaller depth).
  glm::mat4 depthClipFromModel(const glm::vec3& center, float radius) const;
};

// Throws Error(InvalidInput) for a degenerate view (zero scale or camera direction).
ViewProjection makeViewProjection(const View& view, int imageWidth, int imageHeight);

// A view from `cameraPos` whose image is centred on `center` and `imageHeight`
// model units high (synthetic and default views: tests, benchmarks).
View viewCenteredOn(const glm::vec3& center, const glm::vec3& cameraPos, float imageHeight);

// The O of V: right, up and forward for a camera at `cameraPos`
// (up stays world +y unless the camera looks straight down or up).
void viewBasis(const glm::vec3& cameraPos, glm::vec3& right, glm::vec3& up, glm::vec3& forward);

}  // namespace facestyler
