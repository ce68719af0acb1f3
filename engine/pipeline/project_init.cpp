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

}  // namespace

InitReport initProject(const GenericHead& generic, const InitRequest& request) {
  InitReport report;
  FileBatch written;  // every file of the project, renamed into place at the end, the project last
  std::map<fs::path, Image8> mirroredPhotos;  // written with the project; read from here until then
  auto say = [&](const char* format, auto... args) {
    char line[1024];
    std::snprintf(line, sizeof line, format, args...);
    report.lines.push_back(line);
  };
  auto warn = [&](const std::string& w) { report.warnings.push_back(w); };
  const fs::path project = request.output;
  if (project.extension() != ".fsp")
    throwFileError(ErrorKind::InvalidInput, project.string(), "project file must end in .fsp");
  const fs::path dir = project.parent_path().empty() ? fs::path(".") : project.parent_path();
  std::error_code ec;
  fs::create_directories(dir, ec);

  const Image8 front = loadImage8(request.front, initLimits());
  const FaceLandmarks landmarks = detectFaceLandmarks(front, request.front.string(), request.face);
  if (landmarks.faces > 1)
    say("%s: %d faces found; using face %d (%s; numbered left to right from 1; ask for another by its number)",
        request.front.string().c_str(), landmarks.faces, landmarks.face, request.face ? "asked for" : "the largest");
  // The camera: a pinhole from the focal length (given, or the photo's EXIF), else orthographic.
  std::optional<float> focal;
  const float f35 = request.focal35mm      ? *request.focal35mm
                    : request.orthographic ? 0.0f
                                           : probeImage(request.front, initLimits()).focalLength35mm;
  if (f35 > 0.0f) {
    const float diagonal = std::hypot(float(front.width), float(front.height));
    focal = f35 / 43.2666f * diagonal / float(front.height);  // 35 mm film: a 43.27 mm diagonal
  }
  AutoPlacement placed;
  try {
    placed = placeFromLandmarks(generic, landmarks, front.width, front.height, focal);
  } catch (const Error& e) {
    throwFileError(e.kind(), request.front.string(), e.what());  // the kind kept: a limit stays a limit
  }
  say("%s: head turned %.0f, tilted %.0f, rolled %.0f degrees (landmarks fit to %.1f px); %s camera",
      request.front.string().c_str(), placed.yawPitchRoll.x, placed.yawPitchRoll.y, placed.yawPitchRoll.z,
      placed.rmsPixels, focal ? "perspective" : "orthographic");
  CalibratedHead calibrated = calibrate(generic, placed.points);  // proves the points are usable
  auto hair = fitHairHemisphere(calibrated.head);

  FdpFile fdp;
  fdp.points = calibrated.points;
  for (size_t i = 0; i < kHairPointCount; ++i) fdp.points.hair[i] = hair[i];
  const fs::path fdpPath = dir / (project.stem().string() + ".fdp");

  Project p;
  placed.front.fdp = fdpPath.filename().string();
  placed.front.image = relativeTo(request.front, dir);
  p.views.push_back(placed.front);

  // Side views: same camera distance and height as the front, upright; centred on the head.
  const glm::vec3 center = 0.5f * (calibrated.points.at({10, 1}) + calibrated.points.at({10, 2}));
  auto sideView = [&](const std::string& name, glm::vec3 cameraPos, const fs::path& image) {
    View v = placed.front;
    v.name = name;
    v.cameraPos = cameraPos;
    v.imageRotate = 0.0f;
    v.image = relativeTo(image, dir);
    glm::vec3 right, up, forward;
    viewBasis(cameraPos, right, up, forward);
    v.imageTranslate = {glm::dot(center, right), placed.front.imageTranslate.y};
    return v;
  };
  auto mirrored = [&](const fs::path& source, const std::string& side) {
    fs::path out = dir / (project.stem().string() + "_" + side + "_mirrored.png");
    const Image8& img = mirroredPhotos[fs::absolute(out).lexically_normal()] =
        mirrorHorizontal(loadImage8(source, initLimits()));
    written.write(out, [&](const fs::path& tmp) { saveImage(tmp, img); });
    return out;
  };
  std::optional<fs::path> left = request.left, right = request.right;
  if (left && !right) right = mirrored(*left, "right");
  if (right && !left) left = mirrored(*right, "left");
  if (left) p.views.push_back(sideView("left", {1, 0, 0}, *left));
  if (right) p.views.push_back(sideView("right", {-1, 0, 0}, *right));

  // Person masks, one per view, beside the project.
  if (request.segment) {
    std::vector<glm::vec2> face(landmarks.points.begin(), landmarks.points.begin() + 27);  // jaw line and brows
    std::optional<float> frontHairTop;  // the top of the front's silhouette, where the side views find it too
    for (View& v : p.views) {
      const fs::path photoPath = v.name == "front" ? request.front : resolveProjectPath(project, *v.image);
      const auto cached = mirroredPhotos.find(fs::absolute(photoPath).lexically_normal());
      const Image8 photo = v.name == "front"                ? front
                           : cached != mirroredPhotos.end() ? cached->second
                                                            : loadImage8(photoPath, initLimits());
      const auto t0 = std::chrono::steady_clock::now();
      SegmentationSeeds seeds;
      seeds.view = makeViewProjection(v, photo.width, photo.height);
      seeds.head = &calibrated.head.skin;
      if (v.name == "front") seeds.face = face;
      try {
        const bool side = v.name != "front";
        seeds.quick = side;  // a side view: a rough mask to align it from its profile, then the real one
        Image8 mask = segmentPerson(photo, seeds, photoPath.string());
        if (side) {
          seeds.quick = false;
          const ProfileAlignment aligned = alignProfile(v, mask, calibrated.head, frontHairTop);
          if (aligned.aligned) v = aligned.view;
          seeds.view = makeViewProjection(v, photo.width, photo.height);
          mask = segmentPerson(photo, seeds, photoPath.string());
          if (aligned.aligned) {  // refined on the real mask
            // (only a small correction: a large one means the rough mask misled the first step; the
            // roll found on the rough mask stays)
            ProfileAlignment refined = alignProfile(v, mask, calibrated.head, frontHairTop, /*maxRoll=*/0.0f);
            refined.aligned = refined.aligned &&
                              glm::length(refined.shiftPixels) < 0.25f * glm::length(aligned.shiftPixels) + 4.0f &&
                              std::abs(refined.scale - 1.0f) < 0.25f * std::abs(aligned.scale - 1.0f) + 0.02f;
            if (refined.aligned) v = refined.view;
            const glm::vec2 moved = aligned.shiftPixels + (refined.aligned ? refined.shiftPixels : glm::vec2(0.0f));
            const float scale = aligned.scale * (refined.aligned ? refined.scale : 1.0f);
            say("%s: aligned from its profile (the head %.1f%% %s than the front's scale, moved %.0f, %.0f px, "
                "turned %.1f degrees)",
                photoPath.string().c_str(), 100.0f * std::abs(scale - 1.0f), scale >= 1.0f ? "larger" : "smaller",
                moved.x, moved.y, v.imageRotate);
            // The hair's depth and height from this side's outline (its width stays the front's).
            std::array<glm::vec3, kHairPointCount> placedHair{};
            for (size_t i = 0; i < kHairPointCount; ++i) placedHair[i] = fdp.points.hair[i].value_or(hair[i]);
            const HairFit fit =
                fitHairToSilhouette(placedHair, calibrated.head, makeViewProjection(v, photo.width, photo.height), mask,
                                    /*scaleDepth=*/false);
            if (fit.directions >= 6) {
              for (size_t i = 0; i < kHairPointCount; ++i) fdp.points.hair[i] = fit.points[i];
              say("%s: hair fitted to the profile's outline in %d of 37 directions (x%.2f)", photoPath.string().c_str(),
                  fit.directions, fit.meanScale);
            }
          } else {
            warn(photoPath.string() + ": no profile found in its mask; the side view keeps the default alignment");
          }
        }
        const fs::path maskPath = dir / (project.stem().string() + "_" + v.name + "_mask.png");
        written.write(maskPath, [&](const fs::path& tmp) { savePersonMask(tmp, mask); });
        v.mask = maskPath.filename().string();
        if (v.name == "front") {  // the skull inside the person's outline, the hair's outline on it
          FeaturePointSet pulled = calibrated.points;
          if (pullOutlinePointsInside(pulled, calibrated.head, seeds.view, mask) > 0) {
            try {
              calibrated = calibrate(generic, pulled);
            } catch (const Error& e) {
              warn(std::string(e.what()) + "; the skull keeps the generic head's outline");
            }
          }
          hair = fitHairHemisphere(calibrated.head);
          const HairFit fit = fitHairToSilhouette(hair, calibrated.head, seeds.view, mask);
          fdp.points.face = calibrated.points.face;
          for (size_t i = 0; i < kHairPointCount; ++i) fdp.points.hair[i] = fit.points[i];
          say("%s: hair fitted to the outline in %d of 37 directions (volume x%.2f)", photoPath.string().c_str(),
              fit.directions, fit.meanScale);
          frontHairTop = silhouetteTopHeight(v, mask, calibrated.head);
        }
        say("%s: person mask %s (%.0f ms)", photoPath.string().c_str(), maskPath.string().c_str(),
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      } catch (const Error& e) {
        if (e.kind() == ErrorKind::Io) throw;  // the mask could not be written: not a segmentation problem
        warn(std::string(e.what()) + "; view \"" + v.name + "\" is used without a mask");
      }
    }
  }

  written.write(fdpPath, [&](const fs::path& tmp) { writeFdpFile(tmp, fdp); });
  written.write(project, [&](const fs::path& tmp) { writeFsp(tmp, p); });
  written.commit();
  say("created %s (%zu view%s) and %s: 68 landmarks -> %zu feature points placed, the rest from the generic head",
      project.string().c_str(), p.views.size(), p.views.size() == 1 ? "" : "s", fdpPath.string().c_str(),
      landmarkToFdp().size());
  report.project = p;
  report.fdp = fdpPath;
  return report;
}

}  // namespace facestyler
