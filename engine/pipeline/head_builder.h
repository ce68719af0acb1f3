// The whole reconstruction, photos to files (thesis 4.2.5 "Generate Head"),
// through one entry, bakeHead: load the project and its photographs,
// calibrate the generic head, fit each photograph's light, bake the face, hair
// and bust maps on the GPU, finish them (completion, iris, previews), and
// write every output. The stages themselves: pipeline/internal/head_stages.h.
// Also: a baked head loaded back (loadHeadBuild), and the calibration alone.
#pragma once

#include "bake/view_weights.h"
#include "calibration/calibrate.h"
#include "hair/hair_mesh.h"
#include "hair/hair_style.h"
#include "head/generic_head.h"
#include "project/lighting_file.h"
#include "project/project.h"
#include "project/vrml.h"
#include "projection/cylinder.h"
#include "render/head_assets.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace facestyler::gpu {
class Context;
}

namespace facestyler {

// The map sizes a head is baked at unless asked otherwise: every program's default.
inline constexpr uint32_t kDefaultFaceMapSize = 2048;
inline constexpr uint32_t kDefaultHairMapSize = 1024;

struct BuildOptions {
  uint32_t faceMapSize = kDefaultFaceMapSize;
  uint32_t hairMapSize = kDefaultHairMapSize;
  uint32_t bustMapSize = 0;      // 0: half the face map's
  bool bust = true;              // bake the neck and shoulders (false: the head alone, as the thesis's)
  uint32_t maxPhotoSize = 4096;  // larger photographs are box-filtered down ("Prepare Images")
  uint32_t previewSize = 512;
  bool previews = true;
  std::function<void(const std::string& stage, double fraction)> progress;
  std::function<void(const std::string&)> note;  // what a user should hear (a photograph not delit)
};

struct BuildTimings {
  double loadMs = 0, calibrateMs = 0, gpuBakeMs = 0, gpuBakeDeviceMs = -1, writeMs = 0, totalMs = 0;
  double lightFitMs = 0, completionMs = 0;  // parts of gpuBakeMs: the lighting fits, the maps' completion
};

// The calibrated head (the calibrate stage) and the shape the front
// photograph gives its hair and shoulders.
struct HeadShape {
  GenericHead head;        // calibrated
  FeaturePointSet points;  // the complete set calibrated to (derived points filled in)
  CylinderProjection cylinder;
  CylinderProjection hairCylinder;
  FdpFile fdp;          // positions and texture coordinates
  VrmlHair hairVrml;    // the thesis's hair (hair.wrl): the 101 points' 180 triangles
  HairMesh thesisHair;  // the same, by hair point
  HairStyle hairStyle;  // read from the front photograph
  // The hair drawn and exported (HeadAssets::hair, hair_shell.wrl): a finer
  // shell where the person has hair, with per-vertex softness at its edge
  // (this); none for a bald person.
  std::vector<float> hairEdge;
  float shoulderScale = 1.0f;  // the bust's shoulders fitted to the front photograph's (1: as the generic body)
};

// The maps and light a bake makes, besides those the assets draw: each written
// to its file and read back from it.
struct HeadMaps {
  Image8
      shadedFaceMap;  // face.png: the albedo shaded by the front photograph's light (its look, for the thesis's tools)
  Image8 coverage;    // coverage.png: the bake's per-texel confidence (grey)
  Image8 shadedHairMap;   // hair.png: the hair's albedo (HeadAssets::hairMap, hair_albedo.png) shaded likewise
  LightingFile lighting;  // lighting.txt: every view's light, the front's first
  Image8 background;      // background.png: the front photograph with the person taken out (inpainted)
  Image8 iris;
  double irisVisible = 0.0;
};

// A head, baked or loaded: its shape, what draws it (the assets: meshes, the
// albedo maps, the front photograph's light) and its maps.
struct HeadBuild {
  HeadShape shape;
  HeadAssets assets;
  HeadMaps maps;
};

// The calibration alone: the generic head deformed onto `placed`, its
// cylinder, the hair (placed, or fitted to the skull when any hair point is
// missing), the output FDP file, and the assets without their maps (the
// editor's head between bakes). Throws FeaturePointError.
HeadBuild calibrateHead(const GenericHead& generic, const FeaturePointSet& placed);

// A view's photograph decoded for the bake (at most `maxSide` pixels), its
// person mask in alpha.
struct BakePhoto {
  View view;
  Image8 pixels;
  bool masked = false;
};
// A calibration's refusal as a user reads it: "FILE:LINE: feature points ..."
// (the line of the first point at fault, where it has one).
Error featurePointErrorIn(const FeaturePointError& e, const FdpFile& file, const std::string& fileName);
// Every view's photograph, paths resolved against `projectFile` (a program
// that keeps the project in memory and bakes again as its points change, the
// editor, loads them once).
std::vector<BakePhoto> loadBakePhotos(const Project& project, const std::filesystem::path& projectFile,
                                      uint32_t maxSide, const BuildOptions& options = {});

// One bake, as every program asks for it: the head's sources (a project file,
// or feature points and photographs already in memory, as the editor keeps
// them), the options, and where the head goes (nowhere: kept in memory).
// The FDP file points in memory came from (an editor's document): its name and lines
// are what a feature-point error names.
struct PlacedFrom {
  FdpFile file;
  std::string name;
};

struct BakeRequest {
  std::filesystem::path project;                         // read, unless `photos` is given
  FeaturePointSet placed;                                // with `photos`
  std::optional<PlacedFrom> placedFrom;                  // with `placed`, where it came from
  std::shared_ptr<const std::vector<BakePhoto>> photos;  // in memory: `project` unused
  BuildOptions options;                                  // its `note` hears the writing's notes too
  std::optional<std::filesystem::path> output;           // written there as one output set
};

// A baked head, and what only a bake makes: each photograph's share of each
// skin vertex (the views with an image, in project order) and the preview renders.
struct BakedHead {
  HeadBuild build;
  VertexWeights faceWeights;
  Image8 previewFront, previewThreeQuarter;
  size_t views = 0;
  BuildTimings timings;  // the writing's included
  std::vector<std::filesystem::path> written;
};

// The reconstruction, the only way in: its stages (pipeline/internal/head_stages.h)
// in order: load, calibrate, fit lights, bake maps, finish, write.
BakedHead bakeHead(gpu::Context& ctx, const GenericHead& generic, const BakeRequest& request);

// Every file a baked head may hold.
const std::vector<std::string>& headFileNames();

// Writes the outputs into `outDir` (created if needed) as one output set
// (core/output_set.h): face.fdp, face.ppm/.png, hair.wrl + hair.png/.ppm,
// iris.ppm/.png, eyeball.ppm/.png, head.obj, mouth.obj/.png, preview_*.png.
// Readers see the whole previous head until the whole new one replaces it in
// one step; a second bake into `outDir` waits (after telling `note`).
std::vector<std::filesystem::path> writeHeadBuild(const BakedHead& head, const std::filesystem::path& outDir,
                                                  const std::function<void(const std::string&)>& note = {});

// What only loading a baked head gives: the maps' files as read, for exports
// that embed them as they are: the map the skin shows (albedo.png of a lit
// head, else face.png) and the hair map's.
struct LoadedFiles {
  std::vector<std::byte> faceMap, albedoMap, hairMap;
};
struct LoadedHead {
  HeadBuild build;
  LoadedFiles files;
};

// Loads what writeHeadBuild wrote (the current set, resolved once), recalibrating the generic head from face.fdp
// (as an MPEG-4 engine loads an FDP file onto its own model).
LoadedHead loadHeadBuild(const GenericHead& generic, const std::filesystem::path& dir);

}  // namespace facestyler
