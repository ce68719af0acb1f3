// How a view's photograph lies over the head (thesis 4.3.1): the view matrix
// V = O T S R C maps image coordinates to the image plane in model space, and
// its inverse gives each vertex its texture coordinate in that photograph.
//   C: image (u, v) in [0, 1] (v down) -> centred units, image height = 1
//   R: the image rotation (degrees, anticlockwise)
//   S: the image scale (model units per image height, in the image plane)
//   T: the image translation (model units)
//   O: orientation, billboarding the image plane towards the camera position
// The image plane passes through the model origin. Orthographic by default;
// with a focal length f (image heights) the camera is a pinhole on the axis
// through the image centre, at distance D = f * imageScale from the plane, and
// points project onto the plane along rays through it.
#pragma once

#include "project/project.h"

#include <glm/glm.hpp>

namespace facestyler {

struct ViewProjection {
  glm::mat4 modelFromImage{1.0f};  // V: image (u, v) -> the image plane in model space
  // Projective: model -> (u w, v w, depth w, w); depth grows towards the camera
  // (orthographic: the distance along the view direction; w = 1).
  glm::mat4 imageFromModel{1.0f};
  glm::vec3 forward{0, 0, 1};  // unit direction towards the camera
  glm::vec3 right{1, 0, 0}, up{0, 1, 0};
  bool perspective = false;
  glm::vec3 cameraCentre{0.0f};  // perspective: the pinhole, in model space
  float cameraDistance = 0.0f;   // perspective: D, from the image plane

  glm::vec2 textureCoordinate(const glm::vec3& p) const {
    const glm::vec4 h = imageFromModel * glm::vec4(p, 1.0f);
    return glm::vec2(h) / h.w;
  }
  float depth(const glm::vec3& p) const {
    const glm::vec4 h = imageFromModel * glm::vec4(p, 1.0f);
    return h.z / h.w;
  }
  // Unit direction from `p` towards the camera.
  glm::vec3 towardsCamera(const glm::vec3& p) const {
    return perspective ? glm::normalize(cameraCentre - p) : forward;
  }
  // The ray that images onto (u, v): a point on it and its unit direction away from the camera.
  void ray(glm::vec2 uv, glm::vec3& origin, glm::vec3& direction) const;
  // Clip space of this view's depth map for points within `radius` of `center`
  // (nearer the camera = smaller depth). Throws Error(InvalidInput) if a
  // perspective camera lies inside that sphere.
  glm::mat4 depthClipFromModel(const glm::vec3& center, float radius) const;
};

// Throws Error(InvalidInput) for a degenerate view (zero scale or camera
// direction, focal length <= 0).
ViewProjection makeViewProjection(const View& view, int imageWidth, int imageHeight);

// A view from `cameraPos` whose image is centred on `center` and `imageHeight`
// model units high (synthetic and default views: tests, benchmarks).
View viewCenteredOn(const glm::vec3& center, const glm::vec3& cameraPos, float imageHeight);

// The O of V: right, up and forward for a camera at `cameraPos`
// (up stays world +y unless the camera looks straight down or up).
void viewBasis(const glm::vec3& cameraPos, glm::vec3& right, glm::vec3& up, glm::vec3& forward);

}  // namespace facestyler
