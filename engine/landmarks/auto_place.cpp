#include "landmarks/auto_place.h"

#include "projection/view_projection.h"
#include "calibration/rbf.h"
#include "core/error.h"

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>

namespace facestyler {

const std::vector<LandmarkMapping>& landmarkToFdp() {
  // iBUG 68: 0-16 jaw (image left = the person's right), 17-21 right brow,
  // 22-26 left brow, 27-35 nose, 36-41 right eye, 42-47 left eye, 48-59 outer
  // lips, 60-67 inner lips.
  static const std::vector<LandmarkMapping> table = {
      {{2, 1}, {8}},
      {{2, 2}, {62}},
      {{2, 3}, {66}},
      {{2, 4}, {64}},
      {{2, 5}, {60}},
      {{2, 6}, {63}},
      {{2, 7}, {61}},
      {{2, 8}, {65}},
      {{2, 9}, {67}},
      {{2, 11}, {9, 10}},
      {{2, 12}, {6, 7}},
      {{2, 13}, {12, 13}},
      {{2, 14}, {3, 4}},
      {{3, 1}, {43, 44}},
      {{3, 2}, {37, 38}},
      {{3, 3}, {46, 47}},
      {{3, 4}, {40, 41}},
      {{3, 5}, {42, 43, 44, 45, 46, 47}},
      {{3, 6}, {36, 37, 38, 39, 40, 41}},
      {{3, 7}, {45}},
      {{3, 8}, {39}},
      {{3, 11}, {42}},
      {{3, 12}, {36}},
      {{4, 1}, {22}},
      {{4, 2}, {21}},
      {{4, 3}, {24}},
      {{4, 4}, {19}},
      {{4, 5}, {26}},
      {{4, 6}, {17}},
      {{8, 1}, {51}},
      {{8, 2}, {57}},
      {{8, 3}, {54}},
      {{8, 4}, {48}},
      {{8, 5}, {53}},
      {{8, 6}, {49}},
      {{8, 7}, {55}},
      {{8, 8}, {59}},
      {{8, 9}, {50}},
      {{8, 10}, {52}},
      {{9, 1}, {35}},
      {{9, 2}, {31}},
      {{9, 3}, {30}},
      {{9, 4}, {32}},
      {{9, 5}, {34}},
      {{9, 12}, {29}},
      {{9, 15}, {33}},
  };
  return table;
}

namespace {

struct RigidPose {
  glm::mat3 R{1.0f};  // camera from model (OpenCV: x right, y down, z into the scene)
  glm::vec3 t{0.0f};
};

RigidPose solvePose(const std::vector<glm::vec3>& model, const std::vector<glm::vec2>& image, double focalPx, int width,
                    int height) {
  // Solved for the points centred and scaled to unit size (the solvers'
  // tolerances expect that): X_cam = R k (X - m) + t' gives t = t' / k - R m.
  glm::dvec3 m(0.0);
  for (const glm::vec3& p : model) m += glm::dvec3(p);
  m /= double(model.size());
  double spread = 0.0;
  for (const glm::vec3& p : model) spread += glm::dot(glm::dvec3(p) - m, glm::dvec3(p) - m);
  const double k = 1.0 / std::sqrt(std::max(spread / double(model.size()), 1e-12));
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> pixels;
  for (size_t i = 0; i < model.size(); ++i) {
    const glm::dvec3 q = (glm::dvec3(model[i]) - m) * k;
    object.emplace_back(q.x, q.y, q.z);
    pixels.emplace_back(image[i].x, image[i].y);
  }
  const cv::Matx33d K(focalPx, 0, 0.5 * width, 0, focalPx, 0.5 * height, 0, 0, 1);
  cv::Mat rvec, tvec;
  try {
    bool solved = false;
    try {
      solved = cv::solvePnP(object, pixels, K, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_SQPNP);
    } catch (const cv::Exception&) {  // SQPnP refuses nearly affine views (a long lens): EPnP takes them
    }
    if (!solved) solved = cv::solvePnP(object, pixels, K, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_EPNP);
    if (!solved) throw Error(ErrorKind::InvalidInput, "no head pose explains the landmarks");
    cv::solvePnPRefineLM(object, pixels, K, cv::noArray(), rvec, tvec);
  } catch (const cv::Exception& e) {
    throw Error(ErrorKind::InvalidInput, std::string("no head pose explains the landmarks: ") + e.what());
  }
  cv::Matx33d Rm;
  cv::Rodrigues(rvec, Rm);
  RigidPose pose;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) pose.R[c][r] = float(Rm(r, c));
    pose.t[r] = float(tvec.at<double>(r));
  }
  pose.t = pose.t / float(k) - pose.R * glm::vec3(m);
  return pose;
}

}  // namespace

AutoPlacement placeFromLandmarks(const GenericHead& generic, const FaceLandmarks& lm, int width, int height,
                                 std::optional<float> focalLength) {
  const auto& table = landmarkToFdp();
  std::vector<glm::vec2> image;  // pixels
  std::vector<glm::vec3> model;  // generic FDPs
  for (const LandmarkMapping& m : table) {
    glm::vec2 p(0.0f);
    for (int i : m.landmarks) p += lm.points[size_t(i)];
    image.push_back(p / float(m.landmarks.size()));
    model.push_back(generic.point(m.fdp));
  }
  if (width <= 0 || height <= 0) throw Error(ErrorKind::InvalidInput, "landmarks: empty image");
  if (focalLength && !(*focalLength > 0.0f)) throw Error(ErrorKind::InvalidInput, "focal length must be positive");
  glm::vec2 lo = image.front(), hi = image.front();
  for (const glm::vec2& p : image) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const float faceSize = glm::length(hi - lo);
  if (!(faceSize > 4.0f)) throw Error(ErrorKind::InvalidInput, "landmarks are degenerate");

  // Orthographic photographs are solved as seen through a long lens (weak perspective).
  const double focalPx = double(focalLength.value_or(10.0f)) * double(height);
  const RigidPose pose = solvePose(model, image, focalPx, width, height);
  const glm::mat3 Rt = glm::transpose(pose.R);
  const glm::vec3 camX = Rt * glm::vec3(1, 0, 0), camZ = Rt * glm::vec3(0, 0, 1);  // image right, viewing direction
  const glm::vec3 centre = -(Rt * pose.t);                                         // the pinhole, in model space

  AutoPlacement out;
  View& v = out.front;
  v.name = "front";
  v.cameraPos = -camZ;
  glm::vec3 right, up, forward;
  viewBasis(v.cameraPos, right, up, forward);
  const float theta = std::atan2(glm::dot(camX, up), glm::dot(camX, right));
  v.imageRotate = glm::degrees(theta);
  const float fHeights = float(focalPx / double(height));
  if (focalLength) {
    const float D = glm::dot(centre, forward);
    v.focalLength = *focalLength;
    v.imageScale = glm::vec2(D / fHeights);
    v.imageTranslate = {glm::dot(centre, right), glm::dot(centre, up)};
  } else {
    // Scale at the face's depth; the face's centre stays where the fit put it.
    glm::vec3 mean(0.0f);
    for (const glm::vec3& p : model) mean += p;
    mean /= float(model.size());
    const glm::vec3 cam = pose.R * mean + pose.t;
    const float s = cam.z / fHeights;
    const glm::vec2 px = glm::vec2(float(focalPx) * cam.x / cam.z + 0.5f * float(width),
                                   float(focalPx) * cam.y / cam.z + 0.5f * float(height));
    const glm::vec2 c((px.x - 0.5f * float(width)) / float(height), (0.5f * float(height) - px.y) / float(height));
    const glm::vec2 rotated(std::cos(theta) * c.x - std::sin(theta) * c.y,
                            std::sin(theta) * c.x + std::cos(theta) * c.y);
    v.imageScale = glm::vec2(s);
    v.imageTranslate = glm::vec2(glm::dot(mean, right), glm::dot(mean, up)) - s * rotated;
  }
  const ViewProjection vp = makeViewProjection(v, width, height);
  const glm::vec3 cam = glm::normalize(v.cameraPos);
  out.yawPitchRoll = {glm::degrees(std::atan2(cam.x, cam.z)), glm::degrees(std::asin(std::clamp(cam.y, -1.0f, 1.0f))),
                      v.imageRotate};
  double err = 0.0;
  for (size_t i = 0; i < model.size(); ++i) {
    const glm::vec2 px = vp.textureCoordinate(model[i]) * glm::vec2(float(width), float(height));
    err += double(glm::dot(px - image[i], px - image[i]));
  }
  out.rmsPixels = float(std::sqrt(err / double(model.size())));
  if (!(out.rmsPixels < 0.08f * faceSize))
    throw Error(ErrorKind::InvalidInput, "no head pose explains the landmarks (rigid fit off by " +
                                             std::to_string(int(out.rmsPixels)) + " pixels)");
  if (std::abs(out.yawPitchRoll.x) > 55.0f || std::abs(out.yawPitchRoll.y) > 45.0f)
    throw Error(ErrorKind::InvalidInput, "the head is turned too far for a front photograph (yaw " +
                                             std::to_string(int(out.yawPitchRoll.x)) + ", pitch " +
                                             std::to_string(int(out.yawPitchRoll.y)) +
                                             " degrees); give a profile as the left or right view");

  // Model-space targets: each landmark's FDP moved onto its ray, at the generic head's depth.
  std::vector<glm::vec3> controls, targets;
  for (size_t i = 0; i < table.size(); ++i) {
    glm::vec3 origin, dir;
    vp.ray(image[i] / glm::vec2(float(width), float(height)), origin, dir);
    controls.push_back(model[i]);
    targets.push_back(origin + dir * glm::dot(model[i] - origin, dir));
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
