#include "landmarks/auto_place.h"

#include "bake/view_projection.h"
#include "calibration/rbf.h"
#include "core/error.h"

namespace facestyler {

const std::vector<LandmarkMapping>& landmarkToFdp() {
  // iBUG 68: 0-16 jaw (image left = the person's right), 17-21 right brow,
  // 22-26 left brow, 27-35 nose, 36-41 right eye, 42-47 left eye, 48-59 outer
  // lips, 60-67 inner lips.
  static const std::vector<LandmarkMapping> table = {
      {{2, 1}, {8}},         {{2, 2}, {62}},        {{2, 3}, {66}},        {{2, 4}, {64}},
      {{2, 5}, {60}},        {{2, 6}, {63}},        {{2, 7}, {61}},        {{2, 8}, {65}},
      {{2, 9}, {67}},        {{2, 11}, {9, 10}},    {{2, 12}, {6, 7}},     {{2, 13}, {12, 13}},
      {{2, 14}, {3, 4}},     {{3, 1}, {43, 44}},    {{3, 2}, {37, 38}},    {{3, 3}, {46, 47}},
      {{3, 4}, {40, 41}},    {{3, 5}, {42, 43, 44, 45, 46, 47}},           {{3, 6}, {36, 37, 38, 39, 40, 41}},
      {{3, 7}, {45}},        {{3, 8}, {39}},        {{3, 11}, {42}},       {{3, 12}, {36}},
      {{4, 1}, {22}},        {{4, 2}, {21}},        {{4, 3}, {24}},        {{4, 4}, {19}},
      {{4, 5}, {26}},        {{4, 6}, {17}},        {{8, 1}, {51}},        {{8, 2}, {57}},
      {{8, 3}, {54}},        {{8, 4}, {48}},        {{8, 5}, {53}},        {{8, 6}, {49}},
      {{8, 7}, {55}},        {{8, 8}, {59}},        {{8, 9}, {50}},        {{8, 10}, {52}},
      {{9, 1}, {35}},        {{9, 2}, {31}},        {{9, 3}, {30}},        {{9, 4}, {32}},
      {{9, 5}, {34}},        {{9, 12}, {29}},       {{9, 15}, {33}},
  };
  return table;
}

AutoPlacement placeFromLandmarks(const GenericHead& generic, const FaceLandmarks& lm, int width, int height) {
  const auto& table = landmarkToFdp();
  std::vector<glm::vec2> image;  // pixels
  std::vector<glm::vec3> model;  // generic FDPs
  for (const LandmarkMapping& m : table) {
    glm::vec2 p(0.0f);
    for (int i : m.landmarks) p += lm.points[size_t(i)];
    image.push_back(p / float(m.landmarks.size()));
    model.push_back(generic.point(m.fdp));
  }
  // Fit pixel = s * (x, -y) + t (uniform scale, no rotation) by least squares.
  glm::dvec2 mi(0.0), mm(0.0);
  for (size_t i = 0; i < image.size(); ++i) {
    mi += glm::dvec2(image[i]);
    mm += glm::dvec2(model[i].x, -model[i].y);
  }
  mi /= double(image.size());
  mm /= double(image.size());
  double num = 0.0, den = 0.0;
  for (size_t i = 0; i < image.size(); ++i) {
    const glm::dvec2 a = glm::dvec2(model[i].x, -model[i].y) - mm, b = glm::dvec2(image[i]) - mi;
    num += glm::dot(a, b);
    den += glm::dot(a, a);
  }
  if (den <= 0.0 || num <= 0.0) throw Error(ErrorKind::InvalidInput, "landmarks are degenerate");
  const double s = num / den;  // pixels per model unit
  const glm::dvec2 t = mi - s * mm;

  AutoPlacement out;
  View& v = out.front;
  v.name = "front";
  v.cameraPos = {0.0f, 0.0f, 1.0f};
  v.imageScale = glm::vec2(float(double(height) / s));  // model units per image height
  v.imageTranslate = {float((0.5 * width - t.x) / s), float((t.y - 0.5 * height) / s)};
  const ViewProjection vp = makeViewProjection(v, width, height);

  // Model-space targets: x, y back through the view, z from the generic head.
  std::vector<glm::vec3> controls, targets;
  for (size_t i = 0; i < table.size(); ++i) {
    const glm::vec2 uv = image[i] / glm::vec2(float(width), float(height));
    const glm::vec3 onPlane = glm::vec3(vp.modelFromImage * glm::vec4(uv, 0.0f, 1.0f));
    controls.push_back(model[i]);
    targets.push_back(glm::vec3(onPlane.x, onPlane.y, model[i].z));
  }
  // Everything else follows the face smoothly. Anchor the back of the head
  // (no landmark there) so the deformation stays local to the face.
  for (FdpId id : {FdpId{11, 4}, FdpId{11, 6}, FdpId{10, 3}, FdpId{10, 4}, FdpId{7, 1}}) {
    controls.push_back(generic.point(id));
    targets.push_back(generic.point(id));
  }
  const RbfDeformation follow(controls, targets);
  for (size_t i = 0; i < kFaceFdpCount; ++i) out.points.face[i] = follow(generic.fdp[i]);
  for (size_t i = 0; i < table.size(); ++i) out.points[table[i].fdp] = targets[i];
  return out;
}

}  // namespace facestyler
