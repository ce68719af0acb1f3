#include "pipeline/head_builder.h"

#include "calibration/calibrate.h"
#include "core/error.h"
#include "core/output_set.h"
#include "gpu/context.h"
#include "gpu/upload.h"
#include "hair/hair_mesh.h"
#include "head/eye_texture.h"
#include "image/image_io.h"
#include "image/resample.h"
#include "iris/iris.h"
#include "mesh/mesh_import.h"
#include "render/head_preview.h"
#include "segment/person_colours.h"
#include "segment/person_mask.h"

#include <chrono>
#include <future>
#include <tuple>

namespace facestyler {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

void report(const BuildOptions& o, const std::string& stage, double f) {
  if (o.progress) o.progress(stage, f);
}

FdpFile fdpOutputs(const GenericHead& head, const HairMesh& hair, const CylinderProjection& face,
                   const CylinderProjection& hairCyl) {
  FdpFile f;
  for (size_t i = 0; i < kFaceFdpCount; ++i) {
    f.points.face[i] = head.fdp[i];
    f.faceUv[i] = face.uv(head.fdp[i]);
  }
  for (size_t i = 0; i < kHairPointCount; ++i) {
    f.points.hair[i] = hair.points[i];
    f.hairUv[i] = hairCyl.uv(hair.points[i]);
  }
  return f;
}

// Skin, eyes and hair for display, from a calibrated head.
void assembleAssets(HeadBuild& b, const HairMesh& hair, const CylinderProjection& hairCyl) {
  b.assets = headAssetsFor(b.head, b.cylinder);
  b.assets.hair = hairRenderMesh(hair, hairCyl);
  b.hairVrml = {*b.assets.hair, "hair.png"};
}

}  // namespace

Project readBakeProject(const std::filesystem::path& projectFile, FdpFile& placed) {
  Project project = readFsp(projectFile);
  if (project.views.empty()) throwFileError(ErrorKind::InvalidInput, projectFile.string(), "the project has no view");
  const std::string fdpName = project.views.front().fdp;
  for (const View& v : project.views)
    if (v.fdp != fdpName)
      throwFileError(ErrorKind::Format, projectFile.string(),
                     "all views must share one FDP file (view \"" + v.name + "\")");
  placed = readFdpFile(resolveProjectPath(projectFile, fdpName));
  return project;
}

std::vector<BakePhoto> loadBakePhotos(const Project& project, const std::filesystem::path& projectFile,
                                      uint32_t maxSide, const BuildOptions& options) {
  std::vector<BakePhoto> photos;
  size_t done = 0;
  for (const View& v : project.views) {
    ++done;
    if (!v.image) continue;
    const std::filesystem::path photoPath = resolveProjectPath(projectFile, *v.image);
    ImageLimits enough;
    enough.enoughSide = int(maxSide);  // a huge JPEG decodes at a fraction of its size
    Image8 img = loadImage8(photoPath, enough);
    bool masked = hasTransparency(img);  // a cut-out photograph carries its own mask
    if (v.mask) {
      // The mask has the photograph's shape (init writes a huge one's at the
      // size it read); it follows a photograph decoded smaller.
      const ImageInfo stored = probeImage(photoPath, enough);
      Image8 mask = loadPersonMask(resolveProjectPath(projectFile, *v.mask), stored.width, stored.height);
      if (mask.width != img.width || mask.height != img.height) mask = boxResize(mask, img.width, img.height);
      applyPersonMask(img, mask);
      masked = true;
    }
    photos.push_back({v, boxDownsample(img, int(maxSide)), masked});
    report(options, "load", double(done) / double(project.views.size()));
  }
  if (photos.empty()) throwFileError(ErrorKind::InvalidInput, projectFile.string(), "no view has an image to bake");
  return photos;
}

HeadBuild calibrateHead(const GenericHead& generic, const FeaturePointSet& placed) {
  HeadBuild b;
  CalibratedHead calibrated = calibrate(generic, placed);
  b.head = std::move(calibrated.head);
  b.points = calibrated.points;
  b.cylinder = CylinderProjection::fit(b.head.skin);
  std::array<glm::vec3, kHairPointCount> hairPoints{};
  const bool hairPlaced = std::all_of(placed.hair.begin(), placed.hair.end(), [](auto& p) { return p.has_value(); });
  if (hairPlaced) {
    for (size_t i = 0; i < kHairPointCount; ++i) hairPoints[i] = *placed.hair[i];
  } else {
    hairPoints = fitHairHemisphere(b.head);
  }
  const HairMesh hair = buildHairMesh(hairPoints);
  b.hairCylinder = hairCylinder(hair, b.cylinder);
  b.fdp = fdpOutputs(b.head, hair, b.cylinder, b.hairCylinder);
  assembleAssets(b, hair, b.hairCylinder);
  return b;
}

HeadBuild buildHead(gpu::Context& ctx, const GenericHead& generic, const std::filesystem::path& projectFile,
                    const BuildOptions& options) {
  const auto start = Clock::now();
  report(options, "load", 0.0);
  FdpFile placed;
  const Project project = readBakeProject(projectFile, placed);
  const uint32_t maxSide = std::min(options.maxPhotoSize, ctx.device().limits().maxImageDimension2D);
  const std::vector<BakePhoto> photos = loadBakePhotos(project, projectFile, maxSide, options);
  const double loadMs = msSince(start);
  HeadBuild b = buildHead(ctx, generic, placed.points, photos, options);
  b.timings.loadMs = loadMs;
  b.timings.totalMs = msSince(start);
  return b;
}

HeadBuild buildHead(gpu::Context& ctx, const GenericHead& generic, const FeaturePointSet& placed,
                    std::span<const BakePhoto> photos, const BuildOptions& options) {
  const auto start = Clock::now();
  if (photos.empty()) throw Error(ErrorKind::InvalidInput, "bake: no view has an image");
  report(options, "calibrate", 0.0);
  HeadBuild b = calibrateHead(generic, placed);
  b.views = photos.size();
  b.timings.calibrateMs = msSince(start);

  auto t = Clock::now();
  report(options, "bake", 0.0);
  std::vector<gpu::GpuImage> textures;
  std::vector<BakeView> bakeViews;
  textures.reserve(photos.size());
  for (const BakePhoto& p : photos) {
    textures.push_back(uploadBakePhoto(ctx, p.pixels));
    bakeViews.push_back({makeViewProjection(p.view, p.pixels.width, p.pixels.height), &textures.back(), p.masked});
  }
  // The view that looks most directly at the face: the iris and the person's colours come from it.
  size_t frontIndex = 0;
  for (size_t i = 0; i < photos.size(); ++i)
    if (glm::normalize(photos[i].view.cameraPos).z > glm::normalize(photos[frontIndex].view.cameraPos).z)
      frontIndex = i;
  const BakePhoto* front = &photos[frontIndex];
  const PersonColours colours = samplePersonColours(front->pixels, bakeViews[frontIndex].projection, b.head);
  Baker baker(ctx);
  BakeSettings face;
  face.size = options.faceMapSize;
  face.fillColour = colours.skin;
  BakeResult faceMap = baker.bake(b.head.skin, b.head.skin, b.cylinder, bakeViews, face);
  report(options, "bake", 0.6);
  TriangleMesh occluders = b.head.skin;
  {
    const auto base = uint32_t(occluders.vertices.size());
    occluders.vertices.insert(occluders.vertices.end(), b.assets.hair->vertices.begin(), b.assets.hair->vertices.end());
    for (uint32_t i : b.assets.hair->indices) occluders.indices.push_back(base + i);
  }
  BakeSettings hairSettings;
  hairSettings.size = options.hairMapSize;
  if (front->masked) hairSettings.fillColour = colours.hair;  // unmasked, "hair" pixels may be background
  BakeResult hairMap = baker.bake(*b.assets.hair, occluders, b.hairCylinder, bakeViews, hairSettings);
  b.assets.faceMap = std::move(faceMap.map);
  b.assets.hairMap = std::move(hairMap.map);
  b.faceWeights = std::move(faceMap.weights);
  if (faceMap.gpuMs && hairMap.gpuMs) b.timings.gpuBakeDeviceMs = *faceMap.gpuMs + *hairMap.gpuMs;
  b.timings.gpuBakeMs = msSince(t);

  const IrisResult iris = extractIris(
      front->pixels, makeViewProjection(front->view, front->pixels.width, front->pixels.height), b.points, 256);
  b.iris = iris.iris;
  b.irisVisible = iris.visibleFraction;
  b.assets.eyeTexture = composeEye(b.head.eyeTexture, b.iris);

  if (options.previews) {
    report(options, "preview", 0.0);
    const AnimationRig rig = buildAnimationRig(b.head);
    const float yaws[] = {0.0f, 35.0f};
    std::vector<Image8> stills = renderHeadPreviews(ctx, b.assets, rig, yaws, options.previewSize);
    b.previewFront = std::move(stills[0]);
    b.previewThreeQuarter = std::move(stills[1]);
  }
  report(options, "done", 1.0);
  b.timings.totalMs = msSince(start);
  return b;
}

const std::vector<std::string>& headFileNames() {
  static const std::vector<std::string> names = {
      "face.fdp", "face.png",  "face.ppm",  "hair.png",          "hair.ppm",
      "hair.wrl", "iris.png",  "iris.ppm",  "eyeball.png",       "eyeball.ppm",
      "head.obj", "mouth.obj", "mouth.png", "preview_front.png", "preview_three_quarter.png"};
  return names;
}

std::vector<std::filesystem::path> writeHeadBuild(const HeadBuild& b, const std::filesystem::path& outDir,
                                                  const std::function<void(const std::string&)>& note) {
  OutputSetOptions options;
  options.prefix = "bake";
  options.knownNames = headFileNames();
  options.note = note;
  return publishOutputSet(outDir, options, [&](const std::filesystem::path& staging) {
    std::vector<std::string> names;
    std::vector<std::future<void>> pending;  // image encodes run in parallel
    try {
      auto image = [&](const std::string& name, const Image8& img) {
        if (img.empty()) return;
        pending.push_back(std::async(std::launch::async, [&img, path = staging / name] { saveImage(path, img); }));
        names.push_back(name);
      };
      writeFdpFile(staging / "face.fdp", b.fdp);
      names.push_back("face.fdp");
      image("face.png", b.assets.faceMap);
      image("face.ppm", b.assets.faceMap);  // the classic engine loads only PPM
      image("hair.png", b.assets.hairMap);
      image("hair.ppm", b.assets.hairMap);
      writeHairVrml(staging / "hair.wrl", b.hairVrml);
      names.push_back("hair.wrl");
      image("iris.png", b.iris);
      image("iris.ppm", b.iris);
      image("eyeball.png", b.head.eyeTexture);
      image("eyeball.ppm", b.head.eyeTexture);
      writeObj(staging / "head.obj", b.assets.skin, "Face Styler calibrated head; uv = face.png");
      names.push_back("head.obj");
      if (b.assets.mouth) {
        writeObj(staging / "mouth.obj", *b.assets.mouth,
                 "Face Styler mouth interior (teeth, cavity, tongue); uv = mouth.png");
        names.push_back("mouth.obj");
        image("mouth.png", b.assets.mouthMap);
      }
      image("preview_front.png", b.previewFront);
      image("preview_three_quarter.png", b.previewThreeQuarter);
      for (auto& p : pending) p.get();  // rethrows the first failure
    } catch (...) {
      for (auto& p : pending)
        if (p.valid()) p.wait();
      throw;
    }
    return names;
  });
}

HeadBuild loadHeadBuild(const GenericHead& generic, const std::filesystem::path& headDir) {
  const std::filesystem::path dir = resolveOutputSet(headDir);  // one set, even while a bake switches it
  HeadBuild b;
  b.fdp = readFdpFile(dir / "face.fdp");
  // The face map (the largest file) decodes on its own thread while the head is calibrated.
  std::future<std::pair<std::vector<std::byte>, Image8>> face = std::async(std::launch::async, [&dir] {
    std::vector<std::byte> file = readImageFile(dir / "face.png");
    Image8 image = decodeImage8(file, (dir / "face.png").string());
    return std::pair(std::move(file), std::move(image));
  });
  CalibratedHead calibrated = calibrate(generic, b.fdp.points);
  b.head = std::move(calibrated.head);
  b.points = calibrated.points;
  b.cylinder = CylinderProjection::fit(b.head.skin);
  b.assets = headAssetsFor(b.head, b.cylinder);
  std::error_code ec;
  if (std::filesystem::exists(dir / "eyeball.png", ec)) b.assets.eyeTexture = loadImage8(dir / "eyeball.png");
  if (std::filesystem::exists(dir / "hair.wrl", ec)) {
    b.hairVrml = readHairVrml(dir / "hair.wrl");
    b.assets.hair = b.hairVrml.mesh;
    b.hairMapFile = readImageFile(dir / b.hairVrml.textureUrl);
    b.assets.hairMap = decodeImage8(b.hairMapFile, (dir / b.hairVrml.textureUrl).string());
  }
  if (std::filesystem::exists(dir / "iris.png", ec)) {
    b.iris = loadImage8(dir / "iris.png");
    b.assets.eyeTexture = composeEye(b.assets.eyeTexture, b.iris);
  }
  std::tie(b.faceMapFile, b.assets.faceMap) = face.get();
  return b;
}

}  // namespace facestyler
