// A baked head as glTF, as `facestyler export` writes it: the maps chosen by
// the light, the morph set, the body, an animation and its ARKit curves.
// `facestyler web` writes its page's avatar with it too.
#pragma once

#include "export/avatar_shapes.h"
#include "export/head_gltf.h"

#include <cstdint>
#include <string>

namespace facestyler::cli {

struct HeadExport {
  std::string head = "facestyler-demo/head";
  std::string output;
  std::string fap;
  std::string textureFormat = "png";
  uint32_t textureSize = 0;
  std::string semantics;
  std::string light = "photo";
  MorphSet morphSet = MorphSet::All;
  std::string arkitCurves;
  bool headOnly = false;
  bool body = false;
};

// Checks the request before any work (each problem one line naming it), then writes it.
GltfExportReport exportBakedHead(const HeadExport& request);

}  // namespace facestyler::cli
