#include "landmarks/face_landmarks.h"

#include "core/error.h"

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>

namespace facestyler {

FaceLandmarks detectFaceLandmarks(const Image8& photo, const std::string& photoName,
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
  std::vector<dlib::rectangle> faces = detector(gray);
  if (faces.empty() && std::max(photo.width, photo.height) < 1200) {
    dlib::pyramid_up(gray);  // small faces: try once at twice the size
    faces = detector(gray);
    for (auto& f : faces) f = dlib::rectangle(f.left() / 2, f.top() / 2, f.right() / 2, f.bottom() / 2);
    if (!faces.empty()) {
      gray.set_size(photo.height, photo.width);
      for (int y = 0; y < photo.height; ++y)
        for (int x = 0; x < photo.width; ++x) {
          const uint8_t* p = photo.at(x, y);
          gray[y][x] = static_cast<unsigned char>((299 * p[0] + 587 * p[1] + 114 * p[2]) / 1000);
        }
    }
  }
  if (faces.empty()) throwFileError(ErrorKind::InvalidInput, photoName, "no face found in the photograph");
  if (faces.size() > 1)
    throwFileError(ErrorKind::InvalidInput, photoName,
                   std::to_string(faces.size()) + " faces found; the front photograph must show one person");
  const dlib::full_object_detection shape = predictor(gray, faces[0]);
  if (shape.num_parts() != 68)
    throwFileError(ErrorKind::Format, predictorPath.string(), "landmark model does not give 68 points");
  FaceLandmarks out;
  for (unsigned i = 0; i < 68; ++i) out.points[i] = {float(shape.part(i).x()) + 0.5f, float(shape.part(i).y()) + 0.5f};
  out.box = {float(faces[0].left()), float(faces[0].top()), float(faces[0].right()), float(faces[0].bottom())};
  return out;
}

}  // namespace facestyler
