// The reconstruction commands' shared pieces (init, bake, demo).
#pragma once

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

struct InitRequest {
  std::filesystem::path front;
  std::optional<std::filesystem::path> left, right;
  std::filesystem::path output;
  std::optional<int> face;              // which face of a group photo (1 = leftmost); default the largest
  std::optional<float> focal35mm;       // the front camera's focal length, 35 mm equivalent (default: EXIF)
  bool orthographic = false;            // ignore EXIF: orthographic views (the thesis's)
  bool segment = true;                  // write a person mask per view
};
void initProject(const GenericHead& generic, const InitRequest& request);

struct BakeRequest {
  std::filesystem::path project;
  std::filesystem::path output;
  uint32_t faceMapSize = 2048;
  uint32_t hairMapSize = 1024;
  bool previews = true;
};
nlohmann::json bakeProject(gpu::Context& ctx, const GenericHead& generic, const BakeRequest& request);

}  // namespace facestyler::cli
