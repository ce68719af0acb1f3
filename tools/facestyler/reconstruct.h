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

// bakeHead (pipeline/head_builder.h) with a progress bar and notes on stderr; the JSON summary.
nlohmann::json bakeProject(gpu::Context& ctx, const GenericHead& generic, BakeRequest request);

// The demo's photograph: the Grace Hopper portrait of Debian's python-matplotlib-data.
inline constexpr const char* kDemoPhoto = "/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg";

// The demo head, as `demo` and `bench` make it: `photo` set up as root/project/demo.fsp
// (what init found printed when `report`), baked into root/head. Returns the bake's summary.
nlohmann::json buildDemoHead(gpu::Context& ctx, const GenericHead& generic, const std::filesystem::path& root,
                             const std::filesystem::path& photo, bool report);

}  // namespace facestyler::cli
