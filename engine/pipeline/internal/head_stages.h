// The reconstruction's stages, in the order bakeHead runs them, each a
// function of its inputs (the tests run them one by one):
//
//   load        readBakeProject, loadBakePhotos (head_builder.h)
//   calibrate   calibrateHead (head_builder.h), then styleHair from the front photograph
//   fit lights  uploadViews, fitLights: each photograph's light, divided out in the bake
//   bake maps   mapBakes, bakeMaps: the face, the hair and the bust, one MapBake each
//   finish      finishMaps (completion, shading) and finishHead (iris, eyes, previews)
//   write       writeHeadBuild (head_builder.h)
#pragma once

#include "bake/baker.h"
#include "gpu/gpu_image.h"
#include "pipeline/head_builder.h"
#include "pipeline/map_finish.h"
#include "segment/person_colours.h"

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace facestyler {

// A fault in one view (its numbers put the eyes off its photo): the view
// named; bakeHead from a project file names the project too.
struct ViewError : Error {
  using Error::Error;
};

// load: the project and the FDP file its views share (Error(Format) naming the file otherwise).
Project readBakeProject(const std::filesystem::path& projectFile, FdpFile& placed);

// The photographs on the GPU, each as the bake sees it through its view, and
// what the front one (project/project.h) shows of the person.
struct BakeViews {
  std::vector<std::unique_ptr<gpu::GpuImage>> textures;
  std::vector<BakeView> views;  // the photographs' order
  size_t front = 0;
  PersonColours colours;  // sampled from the front photograph on the calibrated head
};
BakeViews uploadViews(gpu::Context& ctx, const HeadShape& shape, std::span<const BakePhoto> photos);

// calibrate, its end: the hair as the front photograph shows it (its style
// estimated, the shell built over the scalp, the hair map's cylinder spanning
// it, the FDP file's hair mapped on it); a bald head shows none.
void styleHair(HeadBuild& b, const BakePhoto& front, const BakeViews& views);

// fit lights: each photograph's light fitted on the skin it sees (`seen`,
// from the face's visibility weights), the front's first and the others drawn
// towards it, then matched to its level where both see the same skin. Sets
// each view's light, shading floor and albedo cap; returns lighting.txt's
// views, the front's first. `note` hears a photograph that could not be delit.
LightingFile fitLights(const GenericHead& head, std::span<BakeView> views, std::span<const BakePhoto> photos,
                       size_t front, const VertexWeights& faceWeights,
                       const std::function<void(const std::string&)>& note);

// The face map's settings (its size, its fill the person's skin): its bake's
// and the visibility the light fit weighs the skin by.
BakeSettings faceBakeSettings(const BuildOptions& options, const PersonColours& colours);

// bake maps: one map baked from the photographs and finished.
enum class MapKind { Face, Hair, Bust };
struct MapBake {
  MapKind kind = MapKind::Face;
  const TriangleMesh* surface = nullptr;  // drawn into the map
  TriangleMesh occluders;                 // decide what each view sees of it
  CylinderProjection cylinder;
  BakeSettings settings;
  std::vector<BakeView> views;
  const VertexWeights* weights = nullptr;  // the visibility already found (the face's, for the light fit)
  std::unique_ptr<gpu::GpuImage> photo;    // a photograph of its own (the bust's, masked to the body)
  FinishOptions finish;
  bool opaque = false;  // alpha 255 everywhere once finished (the bust: nothing shows through it)
};

// The bust fitted to the front photograph's shoulders, and the background
// with the person taken out: the body's mask in that photograph (empty where
// it has no mask of the person, or no bust is baked).
Image8 fitBust(HeadBuild& b, const BakePhoto& front, const BakeView& view, const BuildOptions& options);

// The maps to bake: the face (with `faceWeights`), the hair (the shell's, or
// for a bald head the thesis mesh's, for its files alone) and, where the head
// has a bust and `options` asks for it, the bust from the front photograph
// alone, masked to `body` where it has one. Pointers into `b`, which must
// outlive them.
std::vector<MapBake> mapBakes(gpu::Context& ctx, const HeadBuild& b, const BakeViews& views,
                              std::span<const BakePhoto> photos, const VertexWeights& faceWeights, const Image8& body,
                              const BuildOptions& options);

// Each map baked, in order; `baked(i)` hears each as it is done.
std::vector<BakeResult> bakeMaps(Baker& baker, std::span<const MapBake> maps,
                                 const std::function<void(size_t)>& baked = {});

// finish: what the photographs did not see well completed in albedo, and the
// maps shaded again by `light` (the first on this thread, the others on their own).
std::vector<FinishedMap> finishMaps(std::span<const MapBake> maps, std::span<const BakeResult> baked,
                                    const ShLight& light);

// The finished maps placed in the head: the face's, the hair's, the bust's.
void placeMaps(HeadBuild& b, std::span<const MapBake> maps, std::vector<FinishedMap> finished);

// finish, the eyes: the iris cut from the front photograph (ViewError naming
// the view where it cannot be) and composed into the eyeball's texture.
void finishEyes(HeadBuild& b, const BakePhoto& front);

// finish, the previews: the head rendered from the front and at 35 degrees.
void renderPreviews(gpu::Context& ctx, BakedHead& head, uint32_t size);

}  // namespace facestyler
