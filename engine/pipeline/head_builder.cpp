#include "pipeline/head_builder.h"

#include "core/error.h"
#include "core/output_set.h"
#include "gpu/context.h"
#include "gpu/device.h"
#include "head/eye_texture.h"
#include "image/image_io.h"
#include "image/resample.h"
#include "mesh/mesh_import.h"
#include "pipeline/internal/head_stages.h"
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

// calibrate, fit lights, bake maps, finish.
void runStages(gpu::Context& ctx, const GenericHead& generic, const FeaturePointSet& placed,
               std::span<const BakePhoto> photos, const BuildOptions& options, BakedHead& r) {
  const auto start = Clock::now();
  if (photos.empty()) throw Error(ErrorKind::InvalidInput, "bake: no view has an image");
  report(options, "calibrate", 0.0);
  r.build = calibrateHead(generic, placed);
  HeadBuild& b = r.build;
  r.views = photos.size();
  r.timings.calibrateMs = msSince(start);

  const auto bakeStart = Clock::now();
  report(options, "bake", 0.0);
  BakeViews views = uploadViews(ctx, b.shape, photos);
  const BakePhoto& front = photos[views.front];
  styleHair(b, front, views);
  Baker baker(ctx);
  const VertexWeights faceWeights =
      baker.visibility(b.shape.head.skin, b.shape.head.skin, views.views, faceBakeSettings(options, views.colours));
  const auto fitStart = Clock::now();
  b.maps.lighting = fitLights(b.shape.head, views.views, photos, views.front, faceWeights, options.note);
  b.assets.light = b.maps.lighting.views.front().light;
  r.timings.lightFitMs = msSince(fitStart);

  const Image8 body = fitBust(b, front, views.views[views.front], options);
  if (!options.bust) b.assets.bust.reset();
  const std::vector<MapBake> maps = mapBakes(ctx, b, views, photos, faceWeights, body, options);
  std::vector<BakeResult> baked =
      bakeMaps(baker, maps, [&](size_t i) { report(options, "bake", 0.6 * double(i + 1) / double(maps.size())); });
  const auto completionStart = Clock::now();
  placeMaps(b, maps, finishMaps(maps, baked, b.assets.light));
  r.timings.completionMs = msSince(completionStart);
  r.faceWeights = std::move(baked[0].weights);
  if (baked[0].gpuMs && baked[1].gpuMs) r.timings.gpuBakeDeviceMs = *baked[0].gpuMs + *baked[1].gpuMs;
  r.timings.gpuBakeMs = msSince(bakeStart);

  finishEyes(b, front);
  if (options.previews) {
    report(options, "preview", 0.0);
    renderPreviews(ctx, r, options.previewSize);
  }
  report(options, "done", 1.0);
}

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

BakedHead bakeHead(gpu::Context& ctx, const GenericHead& generic, const BakeRequest& request) {
  const BuildOptions& options = request.options;
  const auto start = Clock::now();
  // load: the project's photographs, or those in memory.
  report(options, "load", 0.0);
  FdpFile placedFile;
  std::optional<Project> project;
  std::vector<BakePhoto> loaded;
  if (!request.photos) {
    project = readBakeProject(request.project, placedFile);
    const uint32_t maxSide = std::min(options.maxPhotoSize, ctx.device().limits().maxImageDimension2D);
    loaded = loadBakePhotos(*project, request.project, maxSide, options);
  }
  const std::span<const BakePhoto> photos = request.photos ? std::span(*request.photos) : std::span(loaded);
  const FeaturePointSet& placed = request.photos ? request.placed : placedFile.points;
  BakedHead r;
  r.timings.loadMs = msSince(start);
  try {
    runStages(ctx, generic, placed, photos, options, r);
  } catch (const FeaturePointError& e) {  // the points' file named, and the line of the point at fault
    if (project)
      throw featurePointErrorIn(e, placedFile,
                                resolveProjectPath(request.project, project->views.front().fdp).string());
    if (request.placedFrom) throw featurePointErrorIn(e, request.placedFrom->file, request.placedFrom->name);
    throw;
  } catch (const ViewError& e) {
    if (project) throw Error(e.kind(), request.project.string() + ": " + e.what());
    throw;
  }
  r.timings.totalMs = msSince(start);
  // write
  if (request.output) {
    const auto t = Clock::now();
    r.written = writeHeadBuild(r, *request.output, options.note);
    r.timings.writeMs = msSince(t);
    r.timings.totalMs += r.timings.writeMs;
  }
  return r;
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

std::vector<std::filesystem::path> writeHeadBuild(const BakedHead& baked, const std::filesystem::path& outDir,
                                                  const std::function<void(const std::string&)>& note) {
  const HeadBuild& b = baked.build;
  const HeadShape& shape = b.shape;
  const HeadMaps& maps = b.maps;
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
      writeFdpFile(staging / "face.fdp", shape.fdp);
      names.push_back("face.fdp");
      // face.png keeps the photograph's shading (what the thesis's tools show);
      // albedo.png and lighting.txt are what this engine lights again.
      const Image8& shaded = maps.shadedFaceMap.empty() ? b.assets.faceMap : maps.shadedFaceMap;
      image("face.png", shaded);
      image("face.ppm", shaded);  // the classic engine loads only PPM
      if (!maps.shadedFaceMap.empty()) image("albedo.png", b.assets.faceMap);
      image("coverage.png", maps.coverage);
      if (!maps.lighting.views.empty()) {
        writeLighting(staging / "lighting.txt", maps.lighting);
        names.push_back("lighting.txt");
      }
      const Image8& hairShaded = maps.shadedHairMap.empty() ? b.assets.hairMap : maps.shadedHairMap;
      image("hair.png", hairShaded);
      image("hair.ppm", hairShaded);
      if (!maps.shadedHairMap.empty()) image("hair_albedo.png", b.assets.hairMap);
      writeHairVrml(staging / "hair.wrl", shape.hairVrml);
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
      image("background.png", maps.background);
      image("iris.png", maps.iris);
      image("iris.ppm", maps.iris);
      image("eyeball.png", shape.head.eyeTexture);
      image("eyeball.ppm", shape.head.eyeTexture);
      writeObj(staging / "head.obj", b.assets.skin, "Face Styler calibrated head; uv = face.png");
      names.push_back("head.obj");
      if (b.assets.mouth) {
        writeObj(staging / "mouth.obj", *b.assets.mouth,
                 "Face Styler mouth interior (teeth, cavity, tongue); uv = mouth.png");
        names.push_back("mouth.obj");
        image("mouth.png", b.assets.mouthMap);
      }
      image("preview_front.png", baked.previewFront);
      image("preview_three_quarter.png", baked.previewThreeQuarter);
      for (auto& p : pending) p.get();  // rethrows the first failure
    } catch (...) {
      for (auto& p : pending)
        if (p.valid()) p.wait();
      throw;
    }
    return names;
  });
}

LoadedHead loadHeadBuild(const GenericHead& generic, const std::filesystem::path& headDir) {
  const std::filesystem::path dir = resolveOutputSet(headDir);  // one set, even while a bake switches it
  LoadedHead loadedHead;
  HeadBuild& b = loadedHead.build;
  HeadShape& shape = b.shape;
  HeadMaps& maps = b.maps;
  LoadedFiles& files = loadedHead.files;
  shape.fdp = readFdpFile(dir / "face.fdp");
  std::error_code ec;
  // With its light: the albedo map is what the skin shows; without (an older bake): face.png under a flat light.
  const bool lit = std::filesystem::exists(dir / "lighting.txt", ec) && std::filesystem::exists(dir / "albedo.png", ec);
  if (lit) maps.lighting = readLighting(dir / "lighting.txt");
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
      return calibrate(generic, shape.fdp.points);
    } catch (const FeaturePointError& e) {  // the head's FDP file named, and the line of the point at fault
      throw featurePointErrorIn(e, shape.fdp, (headDir / "face.fdp").string());
    }
  }();
  shape.head = std::move(calibrated.head);
  shape.points = calibrated.points;
  shape.cylinder = CylinderProjection::fit(shape.head.skin);
  b.assets = headAssetsFor(shape.head, shape.cylinder);
  if (std::filesystem::exists(dir / "eyeball.png", ec)) b.assets.eyeTexture = loadImage8(dir / "eyeball.png");
  if (std::filesystem::exists(dir / "hair.wrl", ec)) {
    shape.hairVrml = readHairVrml(dir / "hair.wrl");
    b.assets.hair = shape.hairVrml.mesh;
    files.hairMap = readImageFile(dir / shape.hairVrml.textureUrl);
    b.assets.hairMap = decodeImage8(files.hairMap, (dir / shape.hairVrml.textureUrl).string());
    if (lit && std::filesystem::exists(dir / "hair_albedo.png", ec)) {
      maps.shadedHairMap = std::move(b.assets.hairMap);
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
    maps.iris = loadImage8(dir / "iris.png");
    b.assets.eyeTexture = composeEye(b.assets.eyeTexture, maps.iris);
  }
  if (lit) {
    std::tie(files.albedoMap, b.assets.faceMap) = face.get();
    b.assets.light = maps.lighting.views.front().light;
  } else {
    std::tie(files.faceMap, b.assets.faceMap) = face.get();
    b.assets.light = ShLight::flat();
  }
  if (std::filesystem::exists(dir / "coverage.png", ec)) maps.coverage = loadImage8(dir / "coverage.png");
  b.assets.bust.reset();
  if (std::filesystem::exists(dir / "bust.wrl", ec)) {
    const VrmlHair bust = readHairVrml(dir / "bust.wrl");
    b.assets.bust = bust.mesh;
    b.assets.bustMap = loadImage8(dir / bust.textureUrl);
  }
  return loadedHead;
}

}  // namespace facestyler
