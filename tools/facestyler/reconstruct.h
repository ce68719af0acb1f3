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

class ProgressBar;

// bakeHead (pipeline/head_builder.h) with a progress bar and notes on stderr; the JSON summary.
// With `bar`, the bake draws on that one from `from` (0-1) to the end.
nlohmann::json bakeProject(gpu::Context& ctx, const GenericHead& generic, BakeRequest request,
                           ProgressBar* bar = nullptr, double from = 0.0);

// init then bake, the demo's layout: the project in root/project/ (init.output, or
// root/project/<photo's stem>.fsp when empty) and the head in root/head/, one progress bar.
nlohmann::json makeHead(gpu::Context& ctx, const GenericHead& generic, const std::filesystem::path& root,
                        InitRequest init, BakeRequest bake, bool report);

// The demo's photograph: the Grace Hopper portrait of Debian's python-matplotlib-data.
inline constexpr const char* kDemoPhoto = "/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg";

// The demo head, as `demo` and `bench` make it: `photo` set up as root/project/demo.fsp
// (what init found printed when `report`), baked into root/head. Returns the bake's summary.
nlohmann::json buildDemoHead(gpu::Context& ctx, const GenericHead& generic, const std::filesystem::path& root,
                             const std::filesystem::path& photo, bool report);

}  // namespace facestyler::cli
