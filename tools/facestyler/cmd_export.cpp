// facestyler export: a baked head as glTF 2.0 (meshes, maps, FAP morph
// targets, head and eye joints; with --fap an animation). No GPU needed.
#include "animation/animation_rig.h"
#include "commands.h"
#include "export_head.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "export/avatar_shapes.h"
#include "export/head_gltf.h"
#include "fap/fap_file.h"
#include "head/generic_head.h"
#include "core/output_set.h"
#include "image/image_io.h"
#include "lighting/sh.h"
#include "pipeline/map_finish.h"
#include "pipeline/playable_head.h"
#include "scene_args.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

namespace facestyler::cli {
namespace {

struct ExportArgs : HeadExport {
  std::string morphs = "all";
};

int runExport(ExportArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  a.morphSet = morphSetFromName(a.morphs);
  const GltfExportReport r = exportBakedHead(a);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %zu meshes, %zu vertices, %zu + %zu + %zu morph targets (skin + mouth + eyes), %zu joints",
              a.output.c_str(), r.meshes, r.vertices, r.skinTargets, r.mouthTargets, r.eyeTargets, r.joints);
  if (r.frames) std::printf(", %zu animation frames", r.frames);
  std::printf("; %.1f MB in %.2f s\n", double(r.bytes) / 1e6, s);
  return 0;
}

}  // namespace

GltfExportReport exportBakedHead(const HeadExport& a) {
  requireBakedHead(a.head);
  const MorphSet morphs = a.morphSet;
  if (a.body && a.headOnly) throw Error(ErrorKind::InvalidInput, "--body and --head-only exclude each other");
  if (!a.arkitCurves.empty()) {
    const std::string ext = std::filesystem::path(a.arkitCurves).extension().string();
    if (ext != ".csv" && ext != ".json")
      throwFileError(ErrorKind::InvalidInput, a.arkitCurves, "the curves' file must end in .csv or .json");
    if (a.fap.empty()) throw Error(ErrorKind::InvalidInput, "--arkit-curves needs a FAP stream (--fap)");
  }
  std::optional<FapStream> stream;
  if (!a.fap.empty()) stream = readFap(a.fap);  // before any work: a bad file fails at once
  if (stream)
    for (const std::string& n : stream->notes) printNote(n);
  const LightMode light = lightModeFromName(a.light);
  const PlayableHead loaded = loadPlayableHead(makeHumanHead(), a.head);
  const HeadBuild& build = loaded.build;
  const AnimationRig& rig = loaded.rig;
  // The maps as the light asks: the photograph's shading baked in (face.png,
  // hair.png), the albedo (flat: for viewers that light it themselves), or the
  // albedo under the studio's light. An older bake has its shading in its maps.
  HeadAssets assets = build.assets;
  std::vector<std::byte> facePng, hairPng;
  if (build.maps.lighting.views.empty()) {
    facePng = loaded.files.faceMap;
    hairPng = loaded.files.hairMap;
  } else if (light == LightMode::Flat) {
    facePng = loaded.files.albedoMap;
  } else if (light == LightMode::Photo) {
    const std::filesystem::path shaded = resolveOutputSet(a.head) / "face.png";
    facePng = readImageFile(shaded);
    assets.faceMap = decodeImage8(facePng, shaded.string());
    if (!build.maps.shadedHairMap.empty()) assets.hairMap = build.maps.shadedHairMap, hairPng = loaded.files.hairMap;
    if (assets.bust) assets.bustMap = shadeMap(assets.bustMap, *assets.bust, assets.light);
  } else {
    const ShLight studio = studioLight();
    assets.faceMap = shadeMap(assets.faceMap, assets.skin, studio);
    if (assets.hair) assets.hairMap = shadeMap(assets.hairMap, *assets.hair, studio);
    if (assets.bust) assets.bustMap = shadeMap(assets.bustMap, *assets.bust, studio);
  }
  if (a.headOnly) assets.bust.reset();
  std::optional<AvatarBody> body;
  if (a.body) {
    if (!assets.bust || assets.bustMap.empty())
      throw Error(ErrorKind::InvalidInput, a.head + ": this head has no bust to stand a body under (bake it again)");
    body = buildAvatarBody(loadMakeHumanBody(), *assets.bust, assets.bustMap, rig);
  }
  GltfExportOptions options;
  options.textureFormat = a.textureFormat;
  options.textureSize = a.textureSize;
  options.morphs = morphs;
  if (body) options.body = &*body;
  options.faceMapPng = &facePng;
  if (!hairPng.empty()) options.hairMapPng = &hairPng;
  if (stream) {
    options.animation = &*stream;
    options.animationName = std::filesystem::path(a.fap).stem().string();
  }
  // The curves complete in a temporary first, renamed into place once the
  // glTF is written: a failure of either leaves neither.
  FileBatch curves;
  if (!a.arkitCurves.empty())
    curves.write(a.arkitCurves, [&](const std::filesystem::path& tmp) {
      writeArkitCurves(tmp, *stream, ArkitFit(build.shape.head, rig));
    });
  const GltfExportReport r = exportHeadGltf(build.shape.head, assets, rig, options, a.output);
  curves.commit();
  if (!a.semantics.empty())
    writeSemantics(a.semantics, build.shape.head);  // the exported head, usable as a generic head
  return r;
}

Command addExportCommand(CLI::App& app, const GlobalOptions&) {
  auto a = std::make_shared<ExportArgs>();
  CLI::App* sub =
      app.add_subcommand("export", "Export a baked head as glTF 2.0 (.glb or .gltf + .bin) with FAP morph targets");
  sub->add_option("head", a->head, "Baked head directory (facestyler bake)")->capture_default_str();
  sub->add_option("-o,--output", a->output, "head.glb or head.gltf")->required();
  sub->add_option("--fap", a->fap, "Also export this FAP file as an animation");
  sub->add_option("--texture-format", a->textureFormat, "png or jpeg (the hair map stays PNG)")
      ->check(CLI::IsMember({"png", "jpeg"}))
      ->capture_default_str();
  sub->add_option("--texture-size", a->textureSize, "Downscale maps to at most this many pixels a side (0 = as baked)")
      ->check(CLI::Range(0u, 16384u));
  sub->add_option("--light", a->light,
                  "Light baked into the maps: photo (the photograph's shading), studio, or flat (the albedo, for "
                  "viewers that light it)")
      ->check(checkLightName)
      ->capture_default_str();
  sub->add_option("--morphs", a->morphs,
                  "Morph targets: mpeg4 (FAPs, visemes, expressions), arkit (ARKit's 52, the Oculus visemes, extras, "
                  "the jaw's and the lids' arc correctives) or all")
      ->capture_default_str();
  sub->add_option("--arkit-curves", a->arkitCurves,
                  "Also write the --fap stream as ARKit weight curves, a row a frame (.csv or .json)");
  sub->add_flag("--body", a->body,
                "A full-body avatar: the generic body under Mixamo / Ready Player Me bone names, skinned, in a "
                "T-pose, coloured from the photo");
  sub->add_flag("--head-only", a->headOnly, "The head alone, without the neck and shoulders");
  sub->add_option(
      "--semantics", a->semantics,
      "Also write the head's semantic JSON: with it the .glb loads as a generic head (generic-head --mesh)");
  sub->footer(
      "Examples:\n  facestyler export me/head -o me.glb\n  facestyler export me/head -o me.glb --body --morphs all "
      "--fap talk.fap");
  return {sub, [a] { return runExport(*a); }};
}

}  // namespace facestyler::cli
