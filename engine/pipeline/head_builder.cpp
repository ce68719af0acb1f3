#include "pipeline/head_builder.h"

#include "calibration/calibrate.h"
#include "core/error.h"
#include "core/output_set.h"
#include "gpu/context.h"
#include "gpu/upload.h"
#include "animation/eyewear.h"
#include "hair/hair_mesh.h"
#include "hair/hair_shell.h"
#include "head/bust.h"
#include "segment/body_mask.h"
#include "head/eye_texture.h"
#include "image/image_io.h"
#include "image/resample.h"
#include "iris/iris.h"
#include "lighting/light_fit.h"
#include "pipeline/map_finish.h"
#include "pipeline/playable_head.h"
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

// The bust's shoulders as wide as the person's in `body` (the front
// photograph's mask of the body), where the photograph shows them whole: the
// generic shoulders scaled about the neck's axis, fully from 6 cm below the
// neck's ring, not at all at the ring; then joined to the neck again.
void fitBustToShoulders(HeadBuild& b, const Image8& body, const ViewProjection& view) {
  TriangleMesh bust = b.head.bust;
  if (bust.vertices.empty()) return;
  float ringY = 1e30f, low = 1e30f;
  for (const Vertex& v : b.head.skin.vertices) ringY = std::min(ringY, v.position.y);
  for (const Vertex& v : bust.vertices) low = std::min(low, v.position.y);
  const float shoulderY = std::max(low + 0.01f, ringY - 0.09f);
  float lo = 1e30f, hi = -1e30f, axisX = 0.0f;
  size_t n = 0;
  for (const Vertex& v : bust.vertices) {
    if (std::abs(v.position.y - shoulderY) > 0.01f) continue;
    const float x = view.textureCoordinate(v.position).x * float(body.width);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    axisX += v.position.x;
    ++n;
  }
  const glm::vec2 mid = view.textureCoordinate(glm::vec3(b.head.point({2, 1}).x, shoulderY, b.head.point({2, 1}).z)) *
                        glm::vec2(body.width, body.height);
  const int width = personWidthAt(body, int(mid.x), int(mid.y));
  if (n == 0 || hi <= lo || width <= 0 || width >= body.width - 2) return;  // not seen, or cut by the frame
  const float scale = std::clamp(float(width) / (hi - lo), 0.8f, 1.35f);
  axisX /= float(n);
  for (Vertex& v : bust.vertices) {
    const float t = std::clamp((ringY - v.position.y) / 0.06f, 0.0f, 1.0f);
    const float s = 1.0f + (scale - 1.0f) * t * t * (3.0f - 2.0f * t);
    v.position.x = axisX + (v.position.x - axisX) * s;
  }
  computeNormals(bust);
  b.head.bust = bust;
  TriangleMesh joined = joinBust(bust, b.head.skin);
  if (!joined.vertices.empty()) b.assets.bust = withCylinderUvs(joined, bustCylinder(joined));
  b.shoulderScale = scale;
}

// The hair as the person wears it (b.hairStyle): the shell over the scalp,
// the hair map's cylinder spanning it, the thesis's mesh and FDP file mapped
// on the same cylinder; a bald head shows none.
void applyHairStyle(HeadBuild& b) {
  if (!b.hairStyle.hair) {
    b.assets.hair.reset();
    b.hairEdge.clear();
    return;
  }
  HairShell shell = buildHairShell(b.head, b.thesisHair, b.hairStyle);
  b.hairCylinder = shellCylinder(shell, b.cylinder);
  mapHairShell(shell, b.hairCylinder);
  b.fdp = fdpOutputs(b.head, b.thesisHair, b.cylinder, b.hairCylinder);
  b.hairVrml = {hairRenderMesh(b.thesisHair, b.hairCylinder), "hair.png"};
  b.assets.hair = std::move(shell.mesh);
  b.assets.hairBlended = true;
  b.hairEdge = std::move(shell.edge);
}

// A fault in one view (its numbers put the eyes off its photo): the view named;
// buildHead from a project file names the project too.
struct ViewError : Error {
  using Error::Error;
};

}  // namespace

Error featurePointErrorIn(const FeaturePointError& e, const FdpFile& file, const std::string& fileName) {
  int line = 0;
  if (!e.points().empty())
    if (const auto i = faceFdpIndex(e.points().front())) line = file.faceLine[*i];
  return Error(e.kind(), fileName + (line ? ":" + std::to_string(line) : std::string()) + ": " + e.what());
}

Project readBakeProject(const std::filesystem::path& projectFile, FdpFile& placed) {
  Project project = readFsp(projectFile);
  if (project.views.empty()) throwFileError(ErrorKind::InvalidInput, projectFile.string(), "the project has no view");
  const std::string fdpName = project.views.front().fdp;
  for (const View& v : project.views)
    if (v.fdp != fdpName)
      throwFileError(ErrorKind::Format, projectFile.string(),
                     "all views must share one FDP file (view \"" + v.name + "\")");
  placed = readFdpFile(requireProjectFile(projectFile, fdpName, "fdp", project.views.front().lines.fdp));
  return project;
}

std::vector<BakePhoto> loadBakePhotos(const Project& project, const std::filesystem::path& projectFile,
                                      uint32_t maxSide, const BuildOptions& options) {
  std::vector<BakePhoto> photos;
  size_t done = 0;
  for (const View& v : project.views) {
    ++done;
    if (!v.image) continue;
    const std::filesystem::path photoPath = requireProjectFile(projectFile, *v.image, "image", v.lines.image);
    ImageLimits enough;
    enough.enoughSide = int(maxSide);  // a huge JPEG decodes at a fraction of its size
    Image8 img = loadImage8(photoPath, enough);
    bool masked = hasTransparency(img);  // a cut-out photograph carries its own mask
    if (v.mask) {
      // The mask has the photograph's shape (init writes a huge one's at the
      // size it read); it follows a photograph decoded smaller.
      const ImageInfo stored = probeImage(photoPath, enough);
      Image8 mask =
          loadPersonMask(requireProjectFile(projectFile, *v.mask, "mask", v.lines.mask), stored.width, stored.height);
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
  b.thesisHair = buildHairMesh(hairPoints);
  b.hairCylinder = hairCylinder(b.thesisHair, b.cylinder);
  b.fdp = fdpOutputs(b.head, b.thesisHair, b.cylinder, b.hairCylinder);
  assembleAssets(b, b.thesisHair, b.hairCylinder);
  b.hairStyle = defaultHairStyle(b.head);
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
  HeadBuild b = [&] {
    try {
      return buildHead(ctx, generic, placed.points, photos, options);
    } catch (const FeaturePointError& e) {  // the FDP file named, and the line of the point at fault
      throw featurePointErrorIn(e, placed, resolveProjectPath(projectFile, project.views.front().fdp).string());
    } catch (const ViewError& e) {
      throw Error(e.kind(), projectFile.string() + ": " + e.what());
    }
  }();
  b.timings.loadMs = loadMs;
  b.timings.totalMs = msSince(start);
  return b;
}

BakedHead bakeHead(gpu::Context& ctx, const GenericHead& generic, const BakeRequest& request) {
  const auto inMemory = [&] {
    try {
      return buildHead(ctx, generic, request.placed, *request.photos, request.options);
    } catch (const FeaturePointError& e) {  // the points' file named, where they came from one
      if (request.placedFrom) throw featurePointErrorIn(e, request.placedFrom->file, request.placedFrom->name);
      throw;
    }
  };
  BakedHead r{request.photos ? inMemory() : buildHead(ctx, generic, request.project, request.options), {}};
  if (request.output) {
    const auto start = Clock::now();
    r.written = writeHeadBuild(r.build, *request.output, request.options.note);
    r.build.timings.writeMs = msSince(start);
    r.build.timings.totalMs += r.build.timings.writeMs;
  }
  return r;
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
  // The front view (project/project.h): the iris and the person's colours come from it.
  std::vector<View> views;
  for (const BakePhoto& photo : photos) views.push_back(photo.view);
  const size_t frontIndex = frontViewIndex(views);
  const BakePhoto* front = &photos[frontIndex];
  const PersonColours colours = samplePersonColours(front->pixels, bakeViews[frontIndex].projection, b.head);
  b.hairStyle = estimateHairStyle(front->pixels, front->masked, bakeViews[frontIndex].projection, b.head, colours.hair,
                                  colours.skin);
  applyHairStyle(b);
  Baker baker(ctx);
  BakeSettings face;
  face.size = options.faceMapSize;
  face.fillColour = colours.skin;
  // Each photograph's light, fitted on the skin it sees, is divided out in the bake.
  const VertexWeights faceWeights = baker.visibility(b.head.skin, b.head.skin, bakeViews, face);
  const auto fitStart = Clock::now();
  std::vector<ViewLighting> lights(photos.size());
  // The front first: the other views' directional terms are drawn towards its light.
  std::vector<size_t> order{frontIndex};
  for (size_t i = 0; i < photos.size(); ++i)
    if (i != frontIndex) order.push_back(i);
  std::optional<ShLight> frontLight;
  std::vector<std::vector<float>> seenBy(photos.size());
  for (const size_t i : order) {
    std::vector<float>& seen = seenBy[i];
    seen.resize(b.head.skin.vertices.size());
    for (size_t v = 0; v < seen.size(); ++v) seen[v] = faceWeights.at(v, i) * faceWeights.total[v];
    LightFitOptions fitOptions;
    if (frontLight) fitOptions.prior = &*frontLight;
    LightFit fit = fitViewLight(b.head, bakeViews[i].projection, photos[i].pixels, seen, fitOptions);
    if (i == frontIndex && fit.lighting.delit) frontLight = fit.lighting.light;
    if (i != frontIndex && frontLight) {  // one albedo where the front and this view see the same skin
      LitPhoto self{&bakeViews[i].projection, &photos[i].pixels, seen, fit.lighting.light};
      const LitPhoto reference{&bakeViews[frontIndex].projection, &photos[frontIndex].pixels, seenBy[frontIndex],
                               *frontLight};
      const glm::vec3 scale = matchLightLevel(b.head, self, reference);
      fit.lighting.light = self.light;
      fit.albedoCap /= scale;
      fit.shadingFloor *= (scale.r + scale.g + scale.b) / 3.0f;
    }
    lights[i] = fit.lighting;
    lights[i].view = photos[i].view.name;
    bakeViews[i].light = fit.lighting.light;
    bakeViews[i].shadingFloor = fit.shadingFloor;
    bakeViews[i].albedoCap = fit.albedoCap;
    if (!fit.note.empty() && options.note)
      options.note("view \"" + photos[i].view.name + "\": " + fit.note + "; its colours go into the map as they are");
  }
  b.lighting.views.push_back(lights[frontIndex]);
  for (size_t i = 0; i < lights.size(); ++i)
    if (i != frontIndex) b.lighting.views.push_back(lights[i]);
  b.assets.light = lights[frontIndex].light;
  b.timings.lightFitMs = msSince(fitStart);
  BakeResult faceMap = baker.bake(b.head.skin, b.head.skin, b.cylinder, bakeViews, face, &faceWeights);
  report(options, "bake", 0.6);
  // The hair map: the shell's (or, for a bald head, the thesis mesh's, for its files alone).
  const TriangleMesh& hairSurface = b.assets.hair ? *b.assets.hair : b.hairVrml.mesh;
  TriangleMesh occluders = b.head.skin;
  {
    const auto base = uint32_t(occluders.vertices.size());
    occluders.vertices.insert(occluders.vertices.end(), hairSurface.vertices.begin(), hairSurface.vertices.end());
    for (uint32_t i : hairSurface.indices) occluders.indices.push_back(base + i);
  }
  BakeSettings hairSettings;
  hairSettings.size = options.hairMapSize;
  if (front->masked) hairSettings.fillColour = colours.hair;  // unmasked, "hair" pixels may be background
  BakeResult hairMap = baker.bake(hairSurface, occluders, b.hairCylinder, bakeViews, hairSettings);
  // The bust: fitted to the front photograph's shoulders, baked from it with
  // the body's mask (the person masks hold the head, not the clothes).
  std::optional<BakeResult> bustMap;
  CylinderProjection bustCyl;
  std::optional<gpu::GpuImage> bodyPhoto;
  if (b.assets.bust && options.bust) {
    const ViewProjection& frontView = bakeViews[frontIndex].projection;
    Image8 body = front->masked ? segmentBody(front->pixels, *b.assets.bust, frontView) : Image8();
    if (!body.empty()) {
      fitBustToShoulders(b, body, frontView);
      b.background = removePerson(front->pixels, body, int(std::clamp(options.faceMapSize / 2, 256u, 1024u)));
    }
    bustCyl = bustCylinder(*b.assets.bust);
    TriangleMesh bustOccluders = occluders;
    const auto base = uint32_t(bustOccluders.vertices.size());
    bustOccluders.vertices.insert(bustOccluders.vertices.end(), b.assets.bust->vertices.begin(),
                                  b.assets.bust->vertices.end());
    for (uint32_t i : b.assets.bust->indices) bustOccluders.indices.push_back(base + i);
    BakeView bustView = bakeViews[frontIndex];
    if (!body.empty()) {
      Image8 pixels = front->pixels;
      applyPersonMask(pixels, body);
      bodyPhoto = uploadBakePhoto(ctx, pixels);
      bustView.photo = &*bodyPhoto;
      bustView.masked = true;
    } else {
      bustView.useMask = false;  // no mask of the body: the photograph as it is
      bustView.masked = false;
    }
    BakeSettings bustSettings;
    bustSettings.size = options.bustMapSize ? options.bustMapSize : std::max(64u, options.faceMapSize / 2);
    bustMap = baker.bake(*b.assets.bust, bustOccluders, bustCyl, std::span(&bustView, 1), bustSettings);
  } else {
    b.assets.bust.reset();
  }
  // What the photographs did not see well, completed in albedo; the face map shaded again for face.png.
  const auto completionStart = Clock::now();
  FinishOptions faceFinish;
  faceFinish.regions = &b.head.region;
  if (b.assets.hair && hairSettings.fillColour) {
    faceFinish.cover = &*b.assets.hair;
    faceFinish.coverEdge = &b.hairEdge;
    faceFinish.coverColour = *hairSettings.fillColour * *hairSettings.fillColour;
  }
  FinishOptions hairFinish;
  hairFinish.vertical = true;
  hairFinish.detail = 1.2f;
  hairFinish.detailScale = 4.0f;  // strands, not pores
  if (b.assets.hair) {
    hairFinish.edge = &b.hairEdge;
    if (colours.skin) hairFinish.transparentNear = *colours.skin * *colours.skin;
  }
  if (hairSettings.fillColour) hairFinish.prior = *hairSettings.fillColour * *hairSettings.fillColour;
  hairFinish.seed = 2;
  auto hairDone = std::async(
      std::launch::async, [&] { return finishMap(hairMap, hairSurface, b.hairCylinder, b.assets.light, hairFinish); });
  std::future<Image8> bustDone;
  if (bustMap)
    bustDone = std::async(std::launch::async, [&] {
      FinishOptions bustFinish;
      bustFinish.seed = 3;
      Image8 m = finishMap(*bustMap, *b.assets.bust, bustCyl, b.assets.light, bustFinish).albedo;
      for (size_t i = 3; i < m.pixels.size(); i += 4) m.pixels[i] = 255;
      return m;
    });
  FinishedMap faceDone = finishMap(faceMap, b.head.skin, b.cylinder, b.assets.light, faceFinish);
  if (bustDone.valid()) b.assets.bustMap = bustDone.get();
  FinishedMap hairFinished = hairDone.get();
  b.timings.completionMs = msSince(completionStart);
  b.assets.faceMap = std::move(faceDone.albedo);
  b.shadedFaceMap = std::move(faceDone.shaded);
  b.coverage = std::move(faceDone.coverage);
  b.assets.hairMap = std::move(hairFinished.albedo);
  b.shadedHairMap = std::move(hairFinished.shaded);
  b.baked.faceWeights = std::move(faceMap.weights);
  if (faceMap.gpuMs && hairMap.gpuMs) b.timings.gpuBakeDeviceMs = *faceMap.gpuMs + *hairMap.gpuMs;
  b.timings.gpuBakeMs = msSince(t);

  const IrisResult iris = [&] {
    try {
      return extractIris(front->pixels, makeViewProjection(front->view, front->pixels.width, front->pixels.height),
                         b.points, 256);
    } catch (const Error& e) {
      throw ViewError(e.kind(), "view \"" + front->view.name + "\": " + e.what());
    }
  }();
  b.iris = iris.iris;
  b.irisVisible = iris.visibleFraction;
  b.assets.eyeTexture = composeEye(b.head.eyeTexture, b.iris);

  if (options.previews) {
    report(options, "preview", 0.0);
    const AnimationRig rig = headRig(b);
    const float yaws[] = {0.0f, 35.0f};
    std::vector<Image8> stills = renderHeadPreviews(ctx, b.assets, rig, yaws, options.previewSize);
    b.baked.previewFront = std::move(stills[0]);
    b.baked.previewThreeQuarter = std::move(stills[1]);
  }
  report(options, "done", 1.0);
  b.timings.totalMs = msSince(start);
  return b;
}

const std::vector<std::string>& headFileNames() {
  static const std::vector<std::string> names = {
      "face.fdp",       "face.png",  "face.ppm",      "albedo.png",        "coverage.png",
      "lighting.txt",   "hair.png",  "hair.ppm",      "hair_albedo.png",   "hair.wrl",
      "hair_shell.wrl", "iris.png",  "iris.ppm",      "eyeball.png",       "eyeball.ppm",
      "head.obj",       "mouth.obj", "mouth.png",     "preview_front.png", "preview_three_quarter.png",
      "bust.png",       "bust.wrl",  "background.png"};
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
      // face.png keeps the photograph's shading (what the thesis's tools show);
      // albedo.png and lighting.txt are what this engine lights again.
      const Image8& shaded = b.shadedFaceMap.empty() ? b.assets.faceMap : b.shadedFaceMap;
      image("face.png", shaded);
      image("face.ppm", shaded);  // the classic engine loads only PPM
      if (!b.shadedFaceMap.empty()) image("albedo.png", b.assets.faceMap);
      image("coverage.png", b.coverage);
      if (!b.lighting.views.empty()) {
        writeLighting(staging / "lighting.txt", b.lighting);
        names.push_back("lighting.txt");
      }
      const Image8& hairShaded = b.shadedHairMap.empty() ? b.assets.hairMap : b.shadedHairMap;
      image("hair.png", hairShaded);
      image("hair.ppm", hairShaded);
      if (!b.shadedHairMap.empty()) image("hair_albedo.png", b.assets.hairMap);
      writeHairVrml(staging / "hair.wrl", b.hairVrml);
      names.push_back("hair.wrl");
      if (b.assets.hair && b.assets.hairBlended) {  // the hair drawn (a bald head has none)
        writeHairVrml(staging / "hair_shell.wrl", {*b.assets.hair, "hair.png"});
        names.push_back("hair_shell.wrl");
      }
      if (b.assets.bust) {  // the bust: fitted to the shoulders and joined to the neck, with its albedo
        writeHairVrml(staging / "bust.wrl", {*b.assets.bust, "bust.png"});
        names.push_back("bust.wrl");
        image("bust.png", b.assets.bustMap);
      }
      image("background.png", b.background);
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
      image("preview_front.png", b.baked.previewFront);
      image("preview_three_quarter.png", b.baked.previewThreeQuarter);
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
  std::error_code ec;
  // With its light: the albedo map is what the skin shows; without (an older bake): face.png under a flat light.
  const bool lit = std::filesystem::exists(dir / "lighting.txt", ec) && std::filesystem::exists(dir / "albedo.png", ec);
  if (lit) b.lighting = readLighting(dir / "lighting.txt");
  // The maps (the largest files) decode on their own threads while the head is calibrated.
  auto decode = [&dir](const char* name) {
    return std::async(std::launch::async, [path = dir / name] {
      std::vector<std::byte> file = readImageFile(path);
      Image8 image = decodeImage8(file, path.string());
      return std::pair(std::move(file), std::move(image));
    });
  };
  // (face.png, the shaded map, is not needed to play a lit head: read by who wants it.)
  std::future<std::pair<std::vector<std::byte>, Image8>> face = decode(lit ? "albedo.png" : "face.png");
  CalibratedHead calibrated = [&] {
    try {
      return calibrate(generic, b.fdp.points);
    } catch (const FeaturePointError& e) {  // the head's FDP file named, and the line of the point at fault
      throw featurePointErrorIn(e, b.fdp, (headDir / "face.fdp").string());
    }
  }();
  b.head = std::move(calibrated.head);
  b.points = calibrated.points;
  b.cylinder = CylinderProjection::fit(b.head.skin);
  b.assets = headAssetsFor(b.head, b.cylinder);
  if (std::filesystem::exists(dir / "eyeball.png", ec)) b.assets.eyeTexture = loadImage8(dir / "eyeball.png");
  if (std::filesystem::exists(dir / "hair.wrl", ec)) {
    b.hairVrml = readHairVrml(dir / "hair.wrl");
    b.assets.hair = b.hairVrml.mesh;
    b.loaded.hairMap = readImageFile(dir / b.hairVrml.textureUrl);
    b.assets.hairMap = decodeImage8(b.loaded.hairMap, (dir / b.hairVrml.textureUrl).string());
    if (lit && std::filesystem::exists(dir / "hair_albedo.png", ec)) {
      b.shadedHairMap = std::move(b.assets.hairMap);
      b.assets.hairMap = loadImage8(dir / "hair_albedo.png");
    }
    // A lit bake draws its hair shell, or no hair for a bald head; an older one the thesis's mesh.
    if (lit) {
      b.assets.hair.reset();
      if (std::filesystem::exists(dir / "hair_shell.wrl", ec)) {
        b.assets.hair = readHairVrml(dir / "hair_shell.wrl").mesh;
        b.assets.hairBlended = true;
      }
    }
  }
  if (std::filesystem::exists(dir / "iris.png", ec)) {
    b.iris = loadImage8(dir / "iris.png");
    b.assets.eyeTexture = composeEye(b.assets.eyeTexture, b.iris);
  }
  if (lit) {
    std::tie(b.loaded.albedoMap, b.assets.faceMap) = face.get();
    b.assets.light = b.lighting.views.front().light;
  } else {
    std::tie(b.loaded.faceMap, b.assets.faceMap) = face.get();
    b.assets.light = ShLight::flat();
  }
  if (std::filesystem::exists(dir / "coverage.png", ec)) b.coverage = loadImage8(dir / "coverage.png");
  b.assets.bust.reset();
  if (std::filesystem::exists(dir / "bust.wrl", ec)) {
    const VrmlHair bust = readHairVrml(dir / "bust.wrl");
    b.assets.bust = bust.mesh;
    b.assets.bustMap = loadImage8(dir / bust.textureUrl);
  }
  return b;
}

}  // namespace facestyler
