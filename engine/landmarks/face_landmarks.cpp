#include "landmarks/face_landmarks.h"

#include "core/error.h"

#include <algorithm>
#include <future>
#include <memory>
#include <mutex>

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>

namespace facestyler {

namespace {

dlib::array2d<unsigned char> greyOf(const Image8& photo, int step) {
  // Every `step`-th pixel's block averaged (a box filter), luma weights.
  const int w = photo.width / step, h = photo.height / step;
  dlib::array2d<unsigned char> gray(h, w);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int sum = 0;
      for (int dy = 0; dy < step; ++dy)
        for (int dx = 0; dx < step; ++dx) {
          const uint8_t* p = photo.at(x * step + dx, y * step + dy);
          sum += 299 * p[0] + 587 * p[1] + 114 * p[2];
        }
      gray[y][x] = static_cast<unsigned char>(sum / (1000 * step * step));
    }
  return gray;
}

using Model = std::shared_ptr<const dlib::shape_predictor>;

std::shared_future<Model> startLoading(const std::filesystem::path& predictorPath) {
  return std::async(std::launch::async,
                    [predictorPath] {
                      std::error_code ec;
                      if (!std::filesystem::is_regular_file(predictorPath, ec))
                        throwFileError(ErrorKind::Io, predictorPath.string(),
                                       "landmark model not found (Debian package libdlib-data)");
                      auto predictor = std::make_shared<dlib::shape_predictor>();
                      try {
                        dlib::deserialize(predictorPath.string()) >> *predictor;
                      } catch (const std::exception& e) {
                        throwFileError(ErrorKind::Format, predictorPath.string(),
                                       std::string("cannot read landmark model: ") + e.what());
                      }
                      return Model(std::move(predictor));
                    })
      .share();
}

std::mutex preloadMutex;
std::filesystem::path preloadedPath;
std::shared_future<Model> preloaded;

std::shared_future<Model> modelFor(const std::filesystem::path& predictorPath) {
  std::lock_guard lock(preloadMutex);
  if (preloaded.valid() && preloadedPath == predictorPath) return preloaded;
  return startLoading(predictorPath);
}

}  // namespace

void preloadLandmarkModel(const std::filesystem::path& predictorPath) {
  std::lock_guard lock(preloadMutex);
  if (preloaded.valid() && preloadedPath == predictorPath) return;
  preloadedPath = predictorPath;
  preloaded = startLoading(predictorPath);
}

FaceLandmarks detectFaceLandmarks(const Image8& photo, const std::string& photoName, std::optional<int> face,
                                  const std::filesystem::path& predictorPath) {
  // The 95 MB model loads (or was preloaded) while the detector looks for faces.
  const std::shared_future<Model> loading = modelFor(predictorPath);
  const dlib::array2d<unsigned char> gray = greyOf(photo, 1);
  dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
  std::vector<dlib::rect_detection> found;
  // Photographs above 2000 pixels a side first at a reduced size (the
  // detector's cost grows with the pixels; faces there are large), then at
  // full size, then doubled for small faces. The model loads meanwhile.
  const int step = std::max(1, (std::max(photo.width, photo.height) + 1999) / 2000);
  if (step > 1) {
    dlib::array2d<unsigned char> small = greyOf(photo, step);
    detector(small, found);
    for (auto& f : found)
      f.rect = dlib::rectangle(f.rect.left() * step, f.rect.top() * step, (f.rect.right() + 1) * step - 1,
                               (f.rect.bottom() + 1) * step - 1);
  }
  if (found.empty()) detector(gray, found);
  if (found.empty() && std::max(photo.width, photo.height) < 1200) {
    dlib::array2d<unsigned char> doubled;
    dlib::pyramid_up(gray, doubled, dlib::pyramid_down<2>());  // small faces: try once at twice the size
    detector(doubled, found);
    for (auto& f : found)
      f.rect = dlib::rectangle(f.rect.left() / 2, f.rect.top() / 2, f.rect.right() / 2, f.rect.bottom() / 2);
  }
  const Model& model = loading.get();
  const dlib::shape_predictor& predictor = *model;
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
      if (found[i].detection_confidence >= 0.5 * best &&
          (chosen == faces.size() || faces[i].area() > faces[chosen].area()))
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

GreyImage greyImage(const Image8& image) {
  GreyImage g;
  g.width = image.width;
  g.height = image.height;
  g.pixels.resize(size_t(image.width) * size_t(image.height));
  const uint8_t* p = image.pixels.data();
  for (size_t i = 0; i < g.pixels.size(); ++i, p += 4)
    g.pixels[i] = uint8_t((299 * p[0] + 587 * p[1] + 114 * p[2]) / 1000);
  return g;
}

struct LandmarkModel::State {
  Model model;
  dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
  std::filesystem::path path;
  dlib::array2d<unsigned char> scratch;
};

namespace {

// The image (or the clamped region of it) as dlib's grey image.
glm::ivec4 copyRegion(const GreyImage& image, std::optional<glm::vec4> region, dlib::array2d<unsigned char>& out) {
  glm::ivec4 r(0, 0, image.width, image.height);
  if (region) {
    r = glm::ivec4(std::clamp(int(std::floor((*region)[0])), 0, image.width),
                   std::clamp(int(std::floor((*region)[1])), 0, image.height),
                   std::clamp(int(std::ceil((*region)[2])), 0, image.width),
                   std::clamp(int(std::ceil((*region)[3])), 0, image.height));
  }
  const int w = std::max(0, r[2] - r[0]), h = std::max(0, r[3] - r[1]);
  out.set_size(h, w);
  for (int y = 0; y < h; ++y)
    std::copy_n(image.pixels.data() + size_t(r[1] + y) * size_t(image.width) + size_t(r[0]), w, &out[y][0]);
  return r;
}

}  // namespace

LandmarkModel::LandmarkModel(const std::filesystem::path& predictor) : state_(std::make_unique<State>()) {
  state_->path = predictor;
  state_->model = modelFor(predictor).get();
}

LandmarkModel::~LandmarkModel() = default;

std::vector<DetectedFace> LandmarkModel::detect(const GreyImage& image, std::optional<glm::vec4> region,
                                                bool upsample) {
  const glm::ivec4 r = copyRegion(image, region, state_->scratch);
  std::vector<DetectedFace> out;
  if (state_->scratch.nr() < 40 || state_->scratch.nc() < 40) return out;
  std::vector<dlib::rect_detection> found;
  float scale = 1.0f;
  if (upsample) {
    dlib::array2d<unsigned char> doubled;
    dlib::pyramid_up(state_->scratch, doubled, dlib::pyramid_down<2>());
    state_->detector(doubled, found);
    scale = 0.5f;
  } else {
    state_->detector(state_->scratch, found);
  }
  for (const auto& f : found)
    out.push_back({glm::vec4(float(f.rect.left()) * scale + float(r[0]), float(f.rect.top()) * scale + float(r[1]),
                             float(f.rect.right()) * scale + float(r[0]), float(f.rect.bottom()) * scale + float(r[1])),
                   f.detection_confidence});
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.box.x < b.box.x; });
  return out;
}

std::array<glm::vec2, 68> LandmarkModel::landmarks(const GreyImage& image, const glm::vec4& box) const {
  dlib::array2d<unsigned char> gray;
  // dlib's predictor reads pixels round the box only; a whole-image view costs one copy.
  const dlib::rectangle rect(long(std::lround(box.x)), long(std::lround(box.y)), long(std::lround(box.z)),
                             long(std::lround(box.w)));
  copyRegion(image, std::nullopt, gray);
  const dlib::full_object_detection shape = (*state_->model)(gray, rect);
  if (shape.num_parts() != 68)
    throwFileError(ErrorKind::Format, state_->path.string(), "landmark model does not give 68 points");
  std::array<glm::vec2, 68> out{};
  for (unsigned i = 0; i < 68; ++i) out[i] = {float(shape.part(i).x()) + 0.5f, float(shape.part(i).y()) + 0.5f};
  return out;
}

}  // namespace facestyler
