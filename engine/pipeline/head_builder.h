// The whole reconstruction, photos to files (thesis 4.2.5 "Generate Head"):
// load the project and its photographs, calibrate the generic head, bake the
// face and hair maps on the GPU, cut the iris, and write every output.
#pragma once

#include "bake/baker.h"
#include "projection/cylinder.h"
#include "project/vrml.h"
#include "head/generic_head.h"
#include "project/project.h"
#include "render/head_assets.h"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace facestyler::gpu {
class Context;
}

namespace facestyler {

struct BuildOptions {
  uint32_t faceMapSize = 2048;
  uint32_t hairMapSize = 1024;
  uint32_t maxPhotoSize = 4096;  // larger photographs are box-filtered down ("Prepare Images")
  uint32_t previewSize = 512;
  bool previews = true;
  std::function<void(const std::string& stage, double fraction)> progress;
};

struct BuildTimings {
  double loadMs = 0, calibrateMs = 0, gpuBakeMs = 0, gpuBakeDeviceMs = -1, writeMs = 0, totalMs = 0;
};

struct HeadBuild {
  GenericHead head;  // calibrated
  CylinderProjection cylinder;
  FdpFile fdp;  // positions and texture coordinates
  HeadAssets assets;
  // loadHeadBuild: face.png and the hair map as read (what assets.faceMap and
  // assets.hairMap were decoded from), for exports that embed them as they are.
  std::vector<std::byte> faceMapFile, hairMapFile;
  VrmlHair hairVrml;
  Image8 iris;
  double irisVisible = 0.0;
  Image8 previewFront, previewThreeQuarter;
  size_t views = 0;
  BuildTimings timings;
};

HeadBuild buildHead(gpu::Context& ctx, const GenericHead& generic, const std::filesystem::path& projectFile,
                    const BuildOptions& options);

// Every file a baked head may hold.
const std::vector<std::string>& headFileNames();

// Writes the outputs into `outDir` (created if needed) as one output set
// (core/output_set.h): face.fdp, face.ppm/.png, hair.wrl + hair.png/.ppm,
// iris.ppm/.png, eyeball.ppm/.png, head.obj, mouth.obj/.png, preview_*.png.
// Readers see the whole previous head until the whole new one replaces it in
// one step; a second bake into `outDir` waits (after telling `note`).
std::vector<std::filesystem::path> writeHeadBuild(const HeadBuild& build, const std::filesystem::path& outDir,
                                                  const std::function<void(const std::string&)>& note = {});

// Loads what writeHeadBuild wrote (the current set, resolved once), recalibrating the generic head from face.fdp
// (as an MPEG-4 engine loads an FDP file onto its own model).
HeadBuild loadHeadBuild(const GenericHead& generic, const std::filesystem::path& dir);

}  // namespace facestyler
