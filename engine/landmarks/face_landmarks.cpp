#include "landmarks/face_landmarks.h"

#include "core/error.h"

#include <algorithm>

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>

namespace facestyler {

FaceLandmarks detectFaceLandmarks(const Image8& photo, const std::string& photoName, std::optional<int> face,
                                  const std::filesystem::path& predictorPath) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(predictorPath, ec))
    throwFileError(ErrorKind::Io, predictorPath.string(), "landmark model not found (Debian package libdlib-data)");
  dlib::shape_predictor predictor;
  try {
    dlib::deserialize(predictorPath.string()) >> predictor;
  } catch (const std::exception& e) {
    throwFileError(ErrorKind::Format, predictorPath.string(), std::string("cannot read landmark model: ") + e.what());
  }
  dlib::array2d<unsigned char> gray(photo.height, photo.width);
  for (int y = 0; y < photo.height; ++y)
    for (int x = 0; x < photo.width; ++x) {
      const uint8_t* p = photo.at(x, y);
      gray[y][x] = static_cast<unsigned char>((299 * p[0] + 587 * p[1] + 114 * p[2]) / 1000);
    }
  dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
  std::vector<dlib::rect_detection> found;
  detector(gray, found);
  if (found.empty() && std::max(photo.width, photo.height) < 1200) {
    dlib::pyramid_up(gray);  // small faces: try once at twice the size
    detector(gray, found);
    for (auto& f : found) f.rect = dlib::rectangle(f.rect.left() / 2, f.rect.top() / 2, f.rect.right() / 2, f.rect.bottom() / 2);
    const auto& faces = found;
    if (!faces.empty()) {
      gray.set_size(photo.height, photo.width);
      for (int y = 0; y < photo.height; ++y)
        for (int x = 0; x < photo.width; ++x) {
          const uint8_t* p = photo.at(x, y);
          gray[y][x] = static_cast<unsigned char>((299 * p[0] + 587 * p[1] + 114 * p[2]) / 1000);
        }
    }
  }
  if (found.empty()) throwFileError(ErrorKind::InvalidInput, photoName, "no face found in the photograph");
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.rect.left() < b.rect.left(); });
  std::vector<dlib::rectangle> faces;
  double best = 0.0;
  for (const auto& f : found) {
    faces.push_back(f.rect);
    best = std::max(best, f.detection_confidence);
  }
  size_t chosen = 0;
  if (face) {
    if (*face < 1 || size_t(*face) > faces.size())
      throwFileError(ErrorKind::InvalidInput, photoName,
                     "face " + std::to_string(*face) + " asked for, but " + std::to_string(faces.size()) +
                         (faces.size() == 1 ? " face was" : " faces were") + " found (numbered left to right from 1)");
    chosen = size_t(*face - 1);
  } else {
    // The largest of the clear detections (a badge or a print on clothing is
    // found too, but with far less confidence than a real face).
    chosen = faces.size();
    for (size_t i = 0; i < faces.size(); ++i)
      if (found[i].detection_confidence >= 0.5 * best && (chosen == faces.size() || faces[i].area() > faces[chosen].area()))
        chosen = i;
  }
  const dlib::full_object_detection shape = predictor(gray, faces[chosen]);
  if (shape.num_parts() != 68)
    throwFileError(ErrorKind::Format, predictorPath.string(), "landmark model does not give 68 points");
  FaceLandmarks out;
  for (unsigned i = 0; i < 68; ++i) out.points[i] = {float(shape.part(i).x()) + 0.5f, float(shape.part(i).y()) + 0.5f};
  const dlib::rectangle& f = faces[chosen];
  out.box = {float(f.left()), float(f.top()), float(f.right()), float(f.bottom())};
  out.face = int(chosen) + 1;
  out.faces = int(faces.size());
  return out;
}

}  // namespace facestyler
