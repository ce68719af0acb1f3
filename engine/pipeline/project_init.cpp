#include "pipeline/project_init.h"

#include "projection/view_projection.h"
#include "calibration/calibrate.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "hair/hair_fit.h"
#include "hair/hair_mesh.h"
#include "image/image_io.h"
#include "image/resample.h"
#include "landmarks/auto_place.h"
#include "segment/person_mask.h"
#include "segment/profile_align.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

namespace facestyler {

namespace fs = std::filesystem;

namespace {

std::string relativeTo(const fs::path& file, const fs::path& dir) {
  std::error_code ec;
  const fs::path rel = fs::relative(fs::absolute(file), fs::absolute(dir), ec);
  return ec || rel.empty() ? fs::absolute(file).string() : rel.string();
}

// Photographs as init reads them: the landmarks and the segmentation need no
// more than 4096 pixels on the longer side, so a JPEG at least twice that
// decodes at 1/2 to 1/8 in the DCT (a 16384 x 16384 one within the decoded
// budget); its mask is written at the size decoded, which the bake scales.
ImageLimits initLimits() {
  ImageLimits limits;
  limits.enoughSide = 4096;
  return limits;
}

// dlib's 68 landmarks: the first 27 are the jaw line and the brows (the face the mask must keep).
constexpr size_t kFaceOutlineLandmarks = 27;

// One `init`: what it says and writes, and what it has found so far. Each
// step is a function; run() calls them in order.
class InitRun {
public:
  InitRun(const GenericHead& generic, const InitRequest& request) : generic_(generic), request_(request) {}

  InitReport run() {
    checkOutput();
    placeFront();
    addSideViews();
    if (request_.segment) maskViews();
    written_.write(fdpPath_, [&](const fs::path& tmp) { writeFdpFile(tmp, fdp_); });
    written_.write(project_, [&](const fs::path& tmp) { writeFsp(tmp, p_); });
    written_.commit();
    say("created %s (%zu view%s) and %s: 68 landmarks -> %zu feature points placed, the rest from the generic head",
        project_.string().c_str(), p_.views.size(), p_.views.size() == 1 ? "" : "s", fdpPath_.string().c_str(),
        landmarkToFdp().size());
    report_.project = p_;
    report_.fdp = fdpPath_;
    return std::move(report_);
  }

private:
  template <typename... Args>
  void say(const char* format, Args... args) {
    char line[1024];
    std::snprintf(line, sizeof line, format, args...);
    report_.lines.emplace_back(line);
  }
  void warn(const std::string& w) { report_.warnings.push_back(w); }

  void checkOutput() {
    project_ = request_.output;
    if (project_.extension() != ".fsp")
      throwFileError(ErrorKind::InvalidInput, project_.string(), "project file must end in .fsp");
    dir_ = project_.parent_path().empty() ? fs::path(".") : project_.parent_path();
    std::error_code ec;
    fs::create_directories(dir_, ec);
  }

  // The camera: a pinhole from the focal length (given, or the photo's EXIF), else orthographic.
  std::optional<float> frontFocal() const {
    const float f35 = request_.focal35mm      ? *request_.focal35mm
                      : request_.orthographic ? 0.0f
                                              : probeImage(request_.front, initLimits()).focalLength35mm;
    if (f35 <= 0.0f) return std::nullopt;
    const float diagonal = std::hypot(float(front_.width), float(front_.height));
    return f35 / 43.2666f * diagonal / float(front_.height);  // 35 mm film: a 43.27 mm diagonal
  }

  // The face's landmarks, the head's pose and camera, the feature points, the
  // calibrated head and a first hair; the front view.
  void placeFront() {
    front_ = loadImage8(request_.front, initLimits());
    landmarks_ = detectFaceLandmarks(front_, request_.front.string(), request_.face);
    if (landmarks_.faces > 1)
      say("%s: %d faces found; using face %d (%s; numbered left to right from 1; ask for another by its number)",
          request_.front.string().c_str(), landmarks_.faces, landmarks_.face,
          request_.face ? "asked for" : "the largest");
    const std::optional<float> focal = frontFocal();
    try {
      placed_ = placeFromLandmarks(generic_, landmarks_, front_.width, front_.height, focal);
    } catch (const Error& e) {
      throwFileError(e.kind(), request_.front.string(), e.what());  // the kind kept: a limit stays a limit
    }
    say("%s: head turned %.0f, tilted %.0f, rolled %.0f degrees (landmarks fit to %.1f px); %s camera",
        request_.front.string().c_str(), placed_.yawPitchRoll.x, placed_.yawPitchRoll.y, placed_.yawPitchRoll.z,
        placed_.rmsPixels, focal ? "perspective" : "orthographic");
    calibrated_ = calibrate(generic_, placed_.points);  // proves the points are usable
    hair_ = fitHairHemisphere(calibrated_.head);
    fdp_.points = calibrated_.points;
    for (size_t i = 0; i < kHairPointCount; ++i) fdp_.points.hair[i] = hair_[i];
    fdpPath_ = dir_ / (project_.stem().string() + ".fdp");
    placed_.front.fdp = fdpPath_.filename().string();
    placed_.front.image = relativeTo(request_.front, dir_);
    placed_.front.role = ViewRole::Front;
    p_.views.push_back(placed_.front);
  }

  // Side views: same camera distance and height as the front, upright; centred
  // on the head. One side given is mirrored for the other.
  void addSideViews() {
    const glm::vec3 center = 0.5f * (calibrated_.points.at({10, 1}) + calibrated_.points.at({10, 2}));
    auto sideView = [&](const std::string& name, ViewRole role, glm::vec3 cameraPos, const fs::path& image) {
      View v = placed_.front;
      v.name = name;
      v.role = role;
      v.cameraPos = cameraPos;
      v.imageRotate = 0.0f;
      v.image = relativeTo(image, dir_);
      glm::vec3 right, up, forward;
      viewBasis(cameraPos, right, up, forward);
      v.imageTranslate = {glm::dot(center, right), placed_.front.imageTranslate.y};
      return v;
    };
    std::optional<fs::path> left = request_.left, right = request_.right;
    if (left && !right) right = mirrored(*left, "right");
    if (right && !left) left = mirrored(*right, "left");
    if (left) p_.views.push_back(sideView("left", ViewRole::Left, {1, 0, 0}, *left));
    if (right) p_.views.push_back(sideView("right", ViewRole::Right, {-1, 0, 0}, *right));
  }

  fs::path mirrored(const fs::path& source, const std::string& side) {
    fs::path out = dir_ / (project_.stem().string() + "_" + side + "_mirrored.png");
    const Image8& img = mirroredPhotos_[fs::absolute(out).lexically_normal()] =
        mirrorHorizontal(loadImage8(source, initLimits()));
    written_.write(out, [&](const fs::path& tmp) { saveImage(tmp, img); });
    return out;
  }

  // Person masks, one per view, beside the project; the front first (its
  // outline sets the skull and the hair the side views are aligned to).
  void maskViews() {
    const size_t front = frontViewIndex(p_.views);
    for (size_t i = 0; i < p_.views.size(); ++i) {
      View& v = p_.views[i];
      const bool isFront = i == front;
      const fs::path photoPath = isFront ? request_.front : resolveProjectPath(project_, *v.image);
      const auto cached = mirroredPhotos_.find(fs::absolute(photoPath).lexically_normal());
      const Image8 photo = isFront                           ? front_
                           : cached != mirroredPhotos_.end() ? cached->second
                                                             : loadImage8(photoPath, initLimits());
      const auto t0 = std::chrono::steady_clock::now();
      try {
        const Image8 mask = isFront ? maskFront(v, photo, photoPath) : maskSide(v, photo, photoPath);
        const fs::path maskPath = dir_ / (project_.stem().string() + "_" + v.name + "_mask.png");
        written_.write(maskPath, [&](const fs::path& tmp) { savePersonMask(tmp, mask); });
        v.mask = maskPath.filename().string();
        say("%s: person mask %s (%.0f ms)", photoPath.string().c_str(), maskPath.string().c_str(),
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      } catch (const Error& e) {
        if (e.kind() == ErrorKind::Io) throw;  // the mask could not be written: not a segmentation problem
        warn(std::string(e.what()) + "; view \"" + v.name + "\" is used without a mask");
      }
    }
  }

  SegmentationSeeds seedsFor(const View& v, const Image8& photo) const {
    SegmentationSeeds seeds;
    seeds.view = makeViewProjection(v, photo.width, photo.height);
    seeds.head = &calibrated_.head.skin;
    return seeds;
  }

  // The front's mask; the skull pulled inside the person's outline and the hair fitted onto it.
  Image8 maskFront(const View& v, const Image8& photo, const fs::path& photoPath) {
    SegmentationSeeds seeds = seedsFor(v, photo);
    faceOutline_.assign(landmarks_.points.begin(), landmarks_.points.begin() + kFaceOutlineLandmarks);
    seeds.face = faceOutline_;
    Image8 mask = segmentPerson(photo, seeds, photoPath.string());
    FeaturePointSet pulled = calibrated_.points;
    if (pullOutlinePointsInside(pulled, calibrated_.head, seeds.view, mask) > 0) {
      try {
        calibrated_ = calibrate(generic_, pulled);
      } catch (const Error& e) {
        warn(std::string(e.what()) + "; the skull keeps the generic head's outline");
      }
    }
    hair_ = fitHairHemisphere(calibrated_.head);
    const HairFit fit = fitHairToSilhouette(hair_, calibrated_.head, seeds.view, mask);
    fdp_.points.face = calibrated_.points.face;
    for (size_t i = 0; i < kHairPointCount; ++i) fdp_.points.hair[i] = fit.points[i];
    say("%s: hair fitted to the outline in %d of 37 directions (volume x%.2f)", photoPath.string().c_str(),
        fit.directions, fit.meanScale);
    frontHairTop_ = silhouetteTopHeight(v, mask, calibrated_.head);
    return mask;
  }

  // A side view's mask: a rough one to align the view from its profile, then
  // the real one, the alignment refined on it, and the hair's depth and height
  // from its outline.
  Image8 maskSide(View& v, const Image8& photo, const fs::path& photoPath) {
    SegmentationSeeds seeds = seedsFor(v, photo);
    seeds.quick = true;
    const Image8 rough = segmentPerson(photo, seeds, photoPath.string());
    seeds.quick = false;
    const ProfileAlignment aligned = alignProfile(v, rough, calibrated_.head, frontHairTop_);
    if (aligned.aligned) v = aligned.view;
    seeds.view = makeViewProjection(v, photo.width, photo.height);
    Image8 mask = segmentPerson(photo, seeds, photoPath.string());
    if (!aligned.aligned) {
      warn(photoPath.string() + ": no profile found in its mask; the side view keeps the default alignment");
      return mask;
    }
    // (the roll found on the rough mask stays)
    ProfileAlignment refined = alignProfile(v, mask, calibrated_.head, frontHairTop_, /*maxRoll=*/0.0f);
    const InitThresholds& th = request_.thresholds;
    refined.aligned =
        refined.aligned &&
        glm::length(refined.shiftPixels) <
            th.refineShiftShare * glm::length(aligned.shiftPixels) + th.refineShiftPixels &&
        std::abs(refined.scale - 1.0f) < th.refineScaleShare * std::abs(aligned.scale - 1.0f) + th.refineScaleSlack;
    if (refined.aligned) v = refined.view;
    const glm::vec2 moved = aligned.shiftPixels + (refined.aligned ? refined.shiftPixels : glm::vec2(0.0f));
    const float scale = aligned.scale * (refined.aligned ? refined.scale : 1.0f);
    say("%s: aligned from its profile (the head %.1f%% %s than the front's scale, moved %.0f, %.0f px, "
        "turned %.1f degrees)",
        photoPath.string().c_str(), 100.0f * std::abs(scale - 1.0f), scale >= 1.0f ? "larger" : "smaller", moved.x,
        moved.y, v.imageRotate);
    fitHairToProfile(v, photo, mask, photoPath);
    return mask;
  }

  // The hair's depth and height from a side's outline (its width stays the front's).
  void fitHairToProfile(const View& v, const Image8& photo, const Image8& mask, const fs::path& photoPath) {
    std::array<glm::vec3, kHairPointCount> placedHair{};
    for (size_t i = 0; i < kHairPointCount; ++i) placedHair[i] = fdp_.points.hair[i].value_or(hair_[i]);
    const HairFit fit =
        fitHairToSilhouette(placedHair, calibrated_.head, makeViewProjection(v, photo.width, photo.height), mask,
                            /*scaleDepth=*/false);
    if (fit.directions < request_.thresholds.minProfileHairDirections) return;
    for (size_t i = 0; i < kHairPointCount; ++i) fdp_.points.hair[i] = fit.points[i];
    say("%s: hair fitted to the profile's outline in %d of 37 directions (x%.2f)", photoPath.string().c_str(),
        fit.directions, fit.meanScale);
  }

  const GenericHead& generic_;
  const InitRequest& request_;
  InitReport report_;
  FileBatch written_;                          // every file of the project, renamed into place at the end
  std::map<fs::path, Image8> mirroredPhotos_;  // written with the project; read from here until then
  fs::path project_, dir_, fdpPath_;
  Image8 front_;
  FaceLandmarks landmarks_;
  std::vector<glm::vec2> faceOutline_;  // the front's jaw line and brows, seeding its mask
  AutoPlacement placed_;
  CalibratedHead calibrated_;
  std::array<glm::vec3, kHairPointCount> hair_{};
  FdpFile fdp_;
  Project p_;
  std::optional<float> frontHairTop_;  // the top of the front's silhouette, where the side views find it too
};

}  // namespace

InitReport initProject(const GenericHead& generic, const InitRequest& request) {
  return InitRun(generic, request).run();
}

}  // namespace facestyler
