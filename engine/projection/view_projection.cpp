#include "projection/view_projection.h"

#include "core/error.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace facestyler {

void viewBasis(const glm::vec3& cameraPos, glm::vec3& right, glm::vec3& up, glm::vec3& forward) {
  forward = glm::normalize(cameraPos);
  const glm::vec3 worldUp = std::abs(forward.y) > 0.999f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
  right = glm::normalize(glm::cross(worldUp, forward));
  up = glm::cross(forward, right);
}

ViewProjection makeViewProjection(const View& view, int imageWidth, int imageHeight) {
  if (imageWidth <= 0 || imageHeight <= 0) throw Error(ErrorKind::InvalidInput, "view \"" + view.name + "\": empty image");
  if (glm::length(view.cameraPos) <= 0.0f || !std::isfinite(glm::length(view.cameraPos)))
    throw Error(ErrorKind::InvalidInput, "view \"" + view.name + "\": camera position must be a non-zero direction");
  if (view.imageScale.x == 0.0f || view.imageScale.y == 0.0f)
    throw Error(ErrorKind::InvalidInput, "view \"" + view.name + "\": image scale must not be zero");
  if (view.focalLength && !(*view.focalLength > 0.0f && std::isfinite(*view.focalLength)))
    throw Error(ErrorKind::InvalidInput, "view \"" + view.name + "\": focal length must be positive");
  ViewProjection vp;
  viewBasis(view.cameraPos, vp.right, vp.up, vp.forward);
  const float aspect = float(imageWidth) / float(imageHeight);

  glm::mat4 C(1.0f);  // (u, v) -> ((u - 0.5) * aspect, 0.5 - v)
  C[0][0] = aspect;
  C[1][1] = -1.0f;
  C[3] = glm::vec4(-0.5f * aspect, 0.5f, 0.0f, 1.0f);
  const glm::mat4 R = glm::rotate(glm::mat4(1.0f), glm::radians(view.imageRotate), glm::vec3(0, 0, 1));
  const glm::mat4 S = glm::scale(glm::mat4(1.0f), glm::vec3(view.imageScale, 1.0f));
  const glm::mat4 T = glm::translate(glm::mat4(1.0f), glm::vec3(view.imageTranslate, 0.0f));
  glm::mat4 O(1.0f);
  O[0] = glm::vec4(vp.right, 0.0f);
  O[1] = glm::vec4(vp.up, 0.0f);
  O[2] = glm::vec4(vp.forward, 0.0f);
  vp.modelFromImage = O * T * S * R * C;
  // Perspective, in the view's frame (x right, y up, z towards the camera):
  // a point projects onto the plane z = 0 along the ray through the pinhole
  // (Tx, Ty, D): x' = x - (Tx / D) z and y' = y - (Ty / D) z over w = 1 - z / D;
  // depth = z / w grows towards the camera as z does.
  glm::mat4 P(1.0f);
  if (view.focalLength) {
    const float D = *view.focalLength * std::abs(view.imageScale.y);
    vp.perspective = true;
    vp.cameraDistance = D;
    vp.cameraCentre = glm::vec3(O * glm::vec4(view.imageTranslate, D, 1.0f));
    P[2][0] = -view.imageTranslate.x / D;
    P[2][1] = -view.imageTranslate.y / D;
    P[2][3] = -1.0f / D;
  }
  vp.imageFromModel = glm::inverse(T * S * R * C) * P * glm::transpose(O);
  return vp;
}

View viewCenteredOn(const glm::vec3& center, const glm::vec3& cameraPos, float imageHeight) {
  View v;
  v.cameraPos = cameraPos;
  glm::vec3 right, up, forward;
  viewBasis(cameraPos, right, up, forward);
  v.imageTranslate = {glm::dot(center, right), glm::dot(center, up)};
  v.imageScale = glm::vec2(imageHeight);
  return v;
}

void ViewProjection::ray(glm::vec2 uv, glm::vec3& origin, glm::vec3& direction) const {
  const glm::vec3 onPlane(modelFromImage * glm::vec4(uv, 0.0f, 1.0f));
  if (perspective) {
    origin = cameraCentre;
    direction = glm::normalize(onPlane - cameraCentre);
  } else {
    origin = onPlane;
    direction = -forward;
  }
}

glm::mat4 ViewProjection::depthClipFromModel(const glm::vec3& center, float radius) const {
  // Clip x, y = 2 * (u, v) - 1 (Vulkan: y = -1 is the first row, v = 0 the image top);
  // z = 0 at the nearest point of the bounding sphere, 1 at the farthest.
  const float zc = glm::dot(center, forward);
  float nearest = zc + radius, farthest = zc - radius;  // distances along forward
  if (perspective) {
    if (nearest >= 0.999f * cameraDistance)
      throw Error(ErrorKind::InvalidInput, "view: the camera is inside the head's bounding sphere");
    auto d = [&](float z) { return z / (1.0f - z / cameraDistance); };
    nearest = d(nearest);
    farthest = d(farthest);
  }
  const float range = nearest - farthest;
  glm::mat4 remap(1.0f);
  remap[0][0] = 2.0f;
  remap[1][1] = 2.0f;
  remap[2][2] = -1.0f / range;
  remap[3] = glm::vec4(-1.0f, -1.0f, nearest / range, 1.0f);
  return remap * imageFromModel;
}

}  // namespace facestyler
