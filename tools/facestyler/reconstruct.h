// The reconstruction commands' shared pieces (init, bake, demo).
#pragma once

#include "pipeline/head_builder.h"
#include "pipeline/project_init.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>

namespace facestyler::gpu {
class Context;
}

namespace facestyler {
struct GenericHead;
}

namespace facestyler::cli {

// Prints what init found and did (stdout) and its warnings (stderr).
void printInitReport(const InitReport& report);

struct BakeRequest {
  std::filesystem::path project;
  std::filesystem::path output;
  uint32_t faceMapSize = kDefaultFaceMapSize;
  uint32_t hairMapSize = kDefaultHairMapSize;
  bool previews = true;
};
nlohmann::json bakeProject(gpu::Context& ctx, const GenericHead& generic, const BakeRequest& request);

}  // namespace facestyler::cli
