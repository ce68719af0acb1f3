#include "pipeline/internal/head_stages.h"

#include "core/error.h"
#include "gpu/context.h"
#include "hair/hair_shell.h"
#include "head/bust.h"
#include "head/eye_texture.h"
#include "image/resample.h"
#include "iris/iris.h"
#include "lighting/light_fit.h"
#include "pipeline/playable_head.h"
#include "render/head_preview.h"
#include "segment/body_mask.h"
#include "segment/person_mask.h"

#include <future>

namespace facestyler {
namespace {

FdpFile fdpOutputs(const HeadShape& s) {
  FdpFile f;
  for (size_t i = 0; i < kFaceFdpCount; ++i) {
    f.points.face[i] = s.head.fdp[i];
    f.faceUv[i] = s.cylinder.uv(s.head.fdp[i]);
  }
  for (size_t i = 0; i < kHairPointCount; ++i) {
    f.points.hair[i] = s.thesisHair.points[i];
    f.hairUv[i] = s.hairCylinder.uv(s.thesisHair.points[i]);
  }
  return f;
}

// The bust's shoulders as wide as the person's in `body` (the front
// photograph's mask of the body), where the photograph shows them whole: the
// generic shoulders scaled about the neck's axis, fully from 6 cm below the
// neck's ring, not at all at the ring; then joined to the neck again.
void fitBustToShoulders(HeadBuild& b, const Image8& body, const ViewProjection& view) {
  HeadShape& s = b.shape;
  TriangleMesh bust = s.head.bust;
  if (bust.vertices.empty()) return;
  float ringY = 1e30f, low = 1e30f;
  for (const Vertex& v : s.head.skin.vertices) ringY = std::min(ringY, v.position.y);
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
  const glm::vec3 neck = s.head.point({2, 1});
  const glm::vec2 mid =
      view.textureCoordinate(glm::vec3(neck.x, shoulderY, neck.z)) * glm::vec2(body.width, body.height);
  const int width = personWidthAt(body, int(mid.x), int(mid.y));
  if (n == 0 || hi <= lo || width <= 0 || width >= body.width - 2) return;  // not seen, or cut by the frame
  const float scale = std::clamp(float(width) / (hi - lo), 0.8f, 1.35f);
  axisX /= float(n);
  for (Vertex& v : bust.vertices) {
    const float t = std::clamp((ringY - v.position.y) / 0.06f, 0.0f, 1.0f);
    const float k = 1.0f + (scale - 1.0f) * t * t * (3.0f - 2.0f * t);
    v.position.x = axisX + (v.position.x - axisX) * k;
  }
  computeNormals(bust);
  s.head.bust = bust;
  TriangleMesh joined = joinBust(bust, s.head.skin);
  if (!joined.vertices.empty()) b.assets.bust = withCylinderUvs(joined, bustCylinder(joined));
  s.shoulderScale = scale;
}

FinishOptions faceFinishing(const HeadBuild& b, const std::optional<glm::vec3>& hairFill) {
  FinishOptions o;
  o.regions = &b.shape.head.region;
  if (b.assets.hair && hairFill) {  // under the shell the fill turns to the hair's colour
    o.cover = &*b.assets.hair;
    o.coverEdge = &b.shape.hairEdge;
    o.coverColour = *hairFill * *hairFill;
  }
  return o;
}

FinishOptions hairFinishing(const HeadBuild& b, const PersonColours& colours, const std::optional<glm::vec3>& fill) {
  FinishOptions o;
  o.vertical = true;
  o.detail = 1.2f;
  o.detailScale = 4.0f;  // strands, not pores
  if (b.assets.hair) {
    o.edge = &b.shape.hairEdge;
    if (colours.skin) o.transparentNear = *colours.skin * *colours.skin;
  }
  if (fill) o.prior = *fill * *fill;
  o.seed = 2;
  return o;
}

}  // namespace

HeadBuild calibrateHead(const GenericHead& generic, const FeaturePointSet& placed) {
  HeadBuild b;
  HeadShape& s = b.shape;
  CalibratedHead calibrated = calibrate(generic, placed);
  s.head = std::move(calibrated.head);
  s.points = calibrated.points;
  s.cylinder = CylinderProjection::fit(s.head.skin);
  std::array<glm::vec3, kHairPointCount> hairPoints{};
  const bool hairPlaced = std::all_of(placed.hair.begin(), placed.hair.end(), [](auto& p) { return p.has_value(); });
  if (hairPlaced) {
    for (size_t i = 0; i < kHairPointCount; ++i) hairPoints[i] = *placed.hair[i];
  } else {
    hairPoints = fitHairHemisphere(s.head);
  }
  s.thesisHair = buildHairMesh(hairPoints);
  s.hairCylinder = hairCylinder(s.thesisHair, s.cylinder);
  s.fdp = fdpOutputs(s);
  b.assets = headAssetsFor(s.head, s.cylinder);
  b.assets.hair = hairRenderMesh(s.thesisHair, s.hairCylinder);
  s.hairVrml = {*b.assets.hair, "hair.png"};
  s.hairStyle = defaultHairStyle(s.head);
  return b;
}

BakeViews uploadViews(gpu::Context& ctx, const HeadShape& shape, std::span<const BakePhoto> photos) {
  BakeViews v;
  std::vector<View> views;
  for (const BakePhoto& p : photos) {
    v.textures.push_back(std::make_unique<gpu::GpuImage>(uploadBakePhoto(ctx, p.pixels)));
    v.views.push_back({makeViewProjection(p.view, p.pixels.width, p.pixels.height), v.textures.back().get(), p.masked});
    views.push_back(p.view);
  }
  v.front = frontViewIndex(views);
  v.colours = samplePersonColours(photos[v.front].pixels, v.views[v.front].projection, shape.head);
  return v;
}

void styleHair(HeadBuild& b, const BakePhoto& front, const BakeViews& views) {
  HeadShape& s = b.shape;
  const ViewProjection& view = views.views[views.front].projection;
  s.hairStyle = estimateHairStyle(front.pixels, front.masked, view, s.head, views.colours.hair, views.colours.skin);
  if (!s.hairStyle.hair) {
    b.assets.hair.reset();
    s.hairEdge.clear();
    return;
  }
  HairShell shell = buildHairShell(s.head, s.thesisHair, s.hairStyle);
  s.hairCylinder = shellCylinder(shell, s.cylinder);
  mapHairShell(shell, s.hairCylinder);
  s.fdp = fdpOutputs(s);
  s.hairVrml = {hairRenderMesh(s.thesisHair, s.hairCylinder), "hair.png"};
  b.assets.hair = std::move(shell.mesh);
  b.assets.hairBlended = true;
  s.hairEdge = std::move(shell.edge);
}

LightingFile fitLights(const GenericHead& head, std::span<BakeView> views, std::span<const BakePhoto> photos,
                       size_t front, const VertexWeights& faceWeights,
                       const std::function<void(const std::string&)>& note) {
  std::vector<ViewLighting> lights(photos.size());
  std::vector<size_t> order{front};
  for (size_t i = 0; i < photos.size(); ++i)
    if (i != front) order.push_back(i);
  std::optional<ShLight> frontLight;
  std::vector<std::vector<float>> seenBy(photos.size());
  for (const size_t i : order) {
    std::vector<float>& seen = seenBy[i];
    seen.resize(head.skin.vertices.size());
    for (size_t v = 0; v < seen.size(); ++v) seen[v] = faceWeights.at(v, i) * faceWeights.total[v];
    LightFitOptions fitOptions;
    if (frontLight) fitOptions.prior = &*frontLight;
    LightFit fit = fitViewLight(head, views[i].projection, photos[i].pixels, seen, fitOptions);
    if (i == front && fit.lighting.delit) frontLight = fit.lighting.light;
    if (i != front && frontLight) {  // one albedo where the front and this view see the same skin
      LitPhoto self{&views[i].projection, &photos[i].pixels, seen, fit.lighting.light};
      const LitPhoto reference{&views[front].projection, &photos[front].pixels, seenBy[front], *frontLight};
      const glm::vec3 scale = matchLightLevel(head, self, reference);
      fit.lighting.light = self.light;
      fit.albedoCap /= scale;
      fit.shadingFloor *= (scale.r + scale.g + scale.b) / 3.0f;
    }
    lights[i] = fit.lighting;
    lights[i].view = photos[i].view.name;
    views[i].light = fit.lighting.light;
    views[i].shadingFloor = fit.shadingFloor;
    views[i].albedoCap = fit.albedoCap;
    if (!fit.note.empty() && note)
      note("view \"" + photos[i].view.name + "\": " + fit.note + "; its colours go into the map as they are");
  }
  LightingFile file;
  file.views.push_back(lights[front]);
  for (size_t i = 0; i < lights.size(); ++i)
    if (i != front) file.views.push_back(lights[i]);
  return file;
}

BakeSettings faceBakeSettings(const BuildOptions& options, const PersonColours& colours) {
  BakeSettings s;
  s.size = options.faceMapSize;
  s.fillColour = colours.skin;
  return s;
}

Image8 fitBust(HeadBuild& b, const BakePhoto& front, const BakeView& view, const BuildOptions& options) {
  if (!b.assets.bust || !options.bust || !front.masked) return {};
  Image8 body = segmentBody(front.pixels, *b.assets.bust, view.projection);
  if (body.empty()) return body;
  fitBustToShoulders(b, body, view.projection);
  b.maps.background = removePerson(front.pixels, body, int(std::clamp(options.faceMapSize / 2, 256u, 1024u)));
  return body;
}

std::vector<MapBake> mapBakes(gpu::Context& ctx, const HeadBuild& b, const BakeViews& views,
                              std::span<const BakePhoto> photos, const VertexWeights& faceWeights, const Image8& body,
                              const BuildOptions& options) {
  const BakePhoto& front = photos[views.front];
  std::vector<MapBake> maps;
  MapBake& face = maps.emplace_back();
  face.kind = MapKind::Face;
  face.surface = &b.shape.head.skin;
  face.occluders = b.shape.head.skin;
  face.cylinder = b.shape.cylinder;
  face.settings = faceBakeSettings(options, views.colours);
  face.views = views.views;
  face.weights = &faceWeights;

  MapBake& hair = maps.emplace_back();
  hair.kind = MapKind::Hair;
  hair.surface = b.assets.hair ? &*b.assets.hair : &b.shape.hairVrml.mesh;
  hair.occluders = b.shape.head.skin;
  appendMesh(hair.occluders, *hair.surface);
  hair.cylinder = b.shape.hairCylinder;
  hair.settings.size = options.hairMapSize;
  if (front.masked) hair.settings.fillColour = views.colours.hair;  // unmasked, "hair" pixels may be background
  hair.views = views.views;
  hair.finish = hairFinishing(b, views.colours, hair.settings.fillColour);
  maps[0].finish = faceFinishing(b, hair.settings.fillColour);

  if (b.assets.bust && options.bust) {
    // Baked from the front photograph with the body's mask (the person masks
    // hold the head, not the clothes).
    MapBake& bust = maps.emplace_back();
    bust.kind = MapKind::Bust;
    bust.surface = &*b.assets.bust;
    bust.occluders = maps[1].occluders;
    appendMesh(bust.occluders, *b.assets.bust);
    bust.cylinder = bustCylinder(*b.assets.bust);
    bust.settings.size = options.bustMapSize ? options.bustMapSize : std::max(64u, options.faceMapSize / 2);
    BakeView view = views.views[views.front];
    if (!body.empty()) {
      Image8 pixels = front.pixels;
      applyPersonMask(pixels, body);
      bust.photo = std::make_unique<gpu::GpuImage>(uploadBakePhoto(ctx, pixels));
      view.photo = bust.photo.get();
      view.masked = true;
    } else {
      view.useMask = false;  // no mask of the body: the photograph as it is
      view.masked = false;
    }
    bust.views = {view};
    bust.finish.seed = 3;
    bust.opaque = true;
  }
  return maps;
}

std::vector<BakeResult> bakeMaps(Baker& baker, std::span<const MapBake> maps,
                                 const std::function<void(size_t)>& baked) {
  std::vector<BakeResult> results;
  for (const MapBake& m : maps) {
    results.push_back(baker.bake(*m.surface, m.occluders, m.cylinder, m.views, m.settings, m.weights));
    if (baked) baked(results.size() - 1);
  }
  return results;
}

std::vector<FinishedMap> finishMaps(std::span<const MapBake> maps, std::span<const BakeResult> baked,
                                    const ShLight& light) {
  auto finish = [&maps, &baked, &light](size_t i) {
    const MapBake& m = maps[i];
    FinishedMap done = finishMap(baked[i], *m.surface, m.cylinder, light, m.finish);
    if (m.opaque)
      for (size_t p = 3; p < done.albedo.pixels.size(); p += 4) done.albedo.pixels[p] = 255;
    return done;
  };
  std::vector<std::future<FinishedMap>> others;
  for (size_t i = 1; i < maps.size(); ++i) others.push_back(std::async(std::launch::async, finish, i));
  std::vector<FinishedMap> finished;
  finished.reserve(maps.size());
  std::exception_ptr failure;
  try {
    if (!maps.empty()) finished.push_back(finish(0));
  } catch (...) {
    failure = std::current_exception();
  }
  for (auto& f : others) {  // every thread joined before any failure leaves
    try {
      finished.push_back(f.get());
    } catch (...) {
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
  return finished;
}

void placeMaps(HeadBuild& b, std::span<const MapBake> maps, std::vector<FinishedMap> finished) {
  for (size_t i = 0; i < maps.size(); ++i) {
    FinishedMap& f = finished[i];
    switch (maps[i].kind) {
      case MapKind::Face:
        b.assets.faceMap = std::move(f.albedo);
        b.maps.shadedFaceMap = std::move(f.shaded);
        b.maps.coverage = std::move(f.coverage);
        break;
      case MapKind::Hair:
        b.assets.hairMap = std::move(f.albedo);
        b.maps.shadedHairMap = std::move(f.shaded);
        break;
      case MapKind::Bust: b.assets.bustMap = std::move(f.albedo); break;
    }
  }
}

void finishEyes(HeadBuild& b, const BakePhoto& front) {
  const IrisResult iris = [&] {
    try {
      return extractIris(front.pixels, makeViewProjection(front.view, front.pixels.width, front.pixels.height),
                         b.shape.points, 256);
    } catch (const Error& e) {
      throw ViewError(e.kind(), "view \"" + front.view.name + "\": " + e.what());
    }
  }();
  b.maps.iris = iris.iris;
  b.maps.irisVisible = iris.visibleFraction;
  b.assets.eyeTexture = composeEye(b.shape.head.eyeTexture, b.maps.iris);
}

void renderPreviews(gpu::Context& ctx, BakedHead& head, uint32_t size) {
  const AnimationRig rig = headRig(head.build);
  const float yaws[] = {0.0f, 35.0f};
  std::vector<Image8> stills = renderHeadPreviews(ctx, head.build.assets, rig, yaws, size);
  head.previewFront = std::move(stills[0]);
  head.previewThreeQuarter = std::move(stills[1]);
}

}  // namespace facestyler
