// facestyler bench-real: the synthetic round trip under real conditions
// (tools/realism/realism.h): PSNR and SSIM of new views, leaked background texels;
// a table on the terminal, realism.csv and realism.json, and the renders.
#include "realism.h"
#include "commands.h"
#include "core/atomic_file.h"
#include "gpu/context.h"
#include "head/generic_head.h"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace facestyler::cli {

namespace {

struct RealArgs {
  std::string output = "facestyler-bench-real";
  uint32_t size = 1024;
  bool portraitsOnly = false;
};

int runRealBench(const GlobalOptions& global, const RealArgs& a) {
  gpu::Context ctx(contextOptions(global));
  const GenericHead generic = makeHumanHead();
  const std::filesystem::path out(a.output);
  std::printf("synthetic round trip under real conditions, %ux%u face map, on %s\n", a.size, a.size,
              ctx.device().info().properties.deviceName);
  std::printf("%-26s %8s %8s %8s %8s %8s %8s %8s %8s %8s %8s %8s %8s %8s %8s %7s\n", "condition", "yaw 0", "yaw -30",
              "yaw +30", "yaw -45", "yaw +45", "yaw -60", "yaw +60", "pitch-20", "pitch+20", "SSIM 30", "leaked",
              "dark", "seamDE", "seam95", "wrap95");
  std::string csv =
      "condition,yaw,pitch,psnr_db,ssim,overlap,dark_fraction,leaked_fraction,leaked_anywhere,seen_fraction,build_ms\n";
  nlohmann::json json = nlohmann::json::array();
  for (const bench::RealismCondition& c : bench::standardConditions()) {
    if (a.portraitsOnly) break;
    const bench::RealismResult r = bench::evaluateRealism(ctx, generic, c, out / c.name, a.size);
    std::printf("%-26s", c.name.c_str());
    nlohmann::json views = nlohmann::json::array();
    for (const bench::NovelView& v : r.views) {
      std::printf(" %6.1fdB", v.psnr);
      char line[256];
      std::snprintf(line, sizeof line, "%s,%.0f,%.0f,%.3f,%.4f,%.4f,%.6f,%.6f,%.6f,%.4f,%.0f\n", c.name.c_str(), v.yaw,
                    v.pitch, v.psnr, v.ssim, v.overlap, v.dark, r.leakedFraction, r.leakedAnywhere, r.seenFraction,
                    r.buildMs);
      csv += line;
      views.push_back({{"yaw", v.yaw},
                       {"pitch", v.pitch},
                       {"psnr_db", v.psnr},
                       {"ssim", v.ssim},
                       {"overlap", v.overlap},
                       {"dark_fraction", v.dark}});
    }
    std::printf(" %8.3f %7.2f%% %7.2f%% %8.2f %8.2f %7.2f\n", r.ssimAt30, 100.0 * r.leakedFraction, 100.0 * r.darkMax,
                r.seams.median, r.seams.p95, r.seams.wrapP95);
    json.push_back({{"condition", c.name},
                    {"psnr_at_30_db", r.psnrAt30},
                    {"ssim_at_30", r.ssimAt30},
                    {"leaked_fraction", r.leakedFraction},
                    {"leaked_anywhere", r.leakedAnywhere},
                    {"seen_fraction", r.seenFraction},
                    {"dark_max", r.darkMax},
                    {"build_ms", r.buildMs},
                    {"psnr_at_45_db", r.psnrAt45},
                    {"psnr_at_60_db", r.psnrAt60},
                    {"seam_delta_e_median", r.seams.median},
                    {"seam_delta_e_p95", r.seams.p95},
                    {"wrap_delta_e_median", r.seams.wrapMedian},
                    {"wrap_delta_e_p95", r.seams.wrapP95},
                    {"views", views}});
  }
  // The Debian portraits: seams, hair all round.
  std::printf("\n%-14s %8s %8s %8s %8s %10s  %s\n", "portrait", "seamDE", "seam95", "wrap95", "build", "hair back",
              "hair (expected: Grace Hopper a cap and short white hair; the astronaut hair to below the ears)");
  nlohmann::json portraits = nlohmann::json::array();
  for (const auto& [name, path] : std::vector<std::pair<std::string, std::string>>{
           {"grace_hopper", "/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg"},
           {"astronaut", "/usr/lib/python3/dist-packages/skimage/data/astronaut.png"}}) {
    if (!std::filesystem::exists(path)) continue;
    const bench::PortraitResult p =
        bench::evaluatePortrait(ctx, generic, name, path, out / ("portrait_" + name), a.size);
    std::printf("%-14s %8.2f %8.2f %8.2f %6.0fms %9.1f%%  %s (%s)\n", name.c_str(), p.seams.median, p.seams.p95,
                p.seams.wrapP95, p.buildMs, 100.0 * p.hairCoverBack, p.hairStyle.c_str(), p.hairEvidence.c_str());
    portraits.push_back({{"portrait", name},
                         {"seam_delta_e_median", p.seams.median},
                         {"seam_delta_e_p95", p.seams.p95},
                         {"wrap_delta_e_p95", p.seams.wrapP95},
                         {"hair_cover_back", p.hairCoverBack},
                         {"hair_style", p.hairStyle},
                         {"hair_evidence", p.hairEvidence},
                         {"build_ms", p.buildMs}});
  }
  json = {{"conditions", json}, {"portraits", portraits}};
  writeFileAtomically(out / "realism.csv", csv);
  writeFileAtomically(out / "realism.json", json.dump(2) + "\n");
  std::printf(
      "wrote %s (realism.csv, realism.json, per condition: photographs, masks, project, reference | result renders)\n",
      out.string().c_str());
  return validationExit(ctx);
}

}  // namespace

Command addBenchRealCommand(CLI::App& app, const GlobalOptions& global) {
  auto a = std::make_shared<RealArgs>();
  CLI::App* sub =
      app.add_subcommand("bench-real", "Reconstruction quality under real conditions (synthetic person, new views)");
  sub->add_option("-o,--output", a->output, "Output directory");
  sub->add_option("--size", a->size, "Face map size")->check(CLI::Range(256, 4096));
  sub->add_flag("--portraits-only", a->portraitsOnly, "Only the Debian portraits (seams, hair from behind)");
  sub->footer("Examples:\n  facestyler bench-real -o bench/real\n  facestyler bench-real --portraits-only --size 1024");
  return {sub, [&global, a] { return runRealBench(global, *a); }};
}

}  // namespace facestyler::cli
