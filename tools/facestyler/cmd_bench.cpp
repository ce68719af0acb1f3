// facestyler bench: frame rate by resolution and mode, and bake time by map
// size and views, with the environment recorded; table, CSV, JSON and PNG.
#include "bench/bench.h"
#include "bench/bench_align.h"
#include "pipeline/playable_head.h"
#include "bench/bench_say.h"
#include "bench/window_run.h"
#include "commands.h"
#include "core/error.h"
#include "core/extent_list.h"
#include "fap/synthetic_stream.h"
#include "gpu/context.h"
#include "head/generic_head.h"
#include "reconstruct.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>

namespace facestyler::cli {

namespace {

struct BenchArgs {
  std::string head;
  std::string fap;
  std::string output = "bench-results";
  std::string environment = "/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg";
  size_t frames = kThesisStreamFrames;
  std::string resolutions = "800x600,1024x768,1280x1024,1280x720,1920x1080";
  std::string bakeSizes = "1024,2048,4096";
  std::string bakeViews = "1,3,5";
  bool noBake = false, noFrames = false;
  bool window = false;
  bool say = false;
  bool align = false;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

void runAlignment(const BenchArgs& a) {
  std::printf("\nforced alignment (recordings in other voices against the transcript's espeak-ng en @ 175):\n");
  std::fflush(stdout);
  const bench::AlignmentReport report = bench::runAlignmentBench(a.output);
  std::printf("\n%s\nwrote %s/align.csv, align.json\n", bench::alignmentTable(report).c_str(), a.output.c_str());
}

int runBench(const GlobalOptions& global, const BenchArgs& a) {
  if (a.align && !a.say) {  // no GPU needed
    runAlignment(a);
    return 0;
  }
  bench::Settings s;
  s.output = a.output;
  s.fap = a.fap;
  s.environment = a.environment;
  s.frames = a.frames;
  try {
    for (const TextExtent& e : parseExtentList(a.resolutions)) s.resolutions.push_back({e.width, e.height});
  } catch (const Error& e) {
    throw Error(e.kind(), std::string("--resolutions: ") + e.what());
  }
  for (bool textured : {true, false})
    for (bool cached : {true, false})
      for (bool full : {true, false})
        if (textured || cached) s.modes.push_back({textured, cached, full});
  for (const std::string& v : split(a.bakeSizes)) s.bakeSizes.push_back(uint32_t(std::stoul(v)));
  for (const std::string& v : split(a.bakeViews)) s.bakeViews.push_back(std::stoi(v));

  const GenericHead generic = makeHumanHead();
  s.generic = &generic;
  gpu::Context ctx(contextOptions(global));
  const nlohmann::json env = bench::environmentInfo(ctx);
  std::printf("Face Styler bench on %s (%s), %s, Vulkan %s, LP_NUM_THREADS=%s, %u CPUs\n",
              env["device"].get<std::string>().c_str(), env["device_type"].get<std::string>().c_str(),
              env["driver"].get<std::string>().c_str(), env["vulkan"].get<std::string>().c_str(),
              env["lp_num_threads"].get<std::string>().c_str(), env["cpu_count"].get<unsigned>());

  // The demo head, built on first use.
  s.head = a.head.empty() ? std::filesystem::path(a.output) / "demo" / "head" : std::filesystem::path(a.head);
  if (!std::filesystem::exists(s.head / "face.fdp")) {
    if (!a.head.empty()) requireBakedHead(s.head);
    buildDemoHead(ctx, generic, std::filesystem::path(a.output) / "demo", kDemoPhoto, false);
  }
  s.bakeProjectFdp = s.head / "face.fdp";

  std::vector<bench::FrameCell> frames;
  std::vector<bench::BakeCell> bakes;
  if (!a.noFrames) {
    std::printf("\nframes (%zu per cell, unthrottled, headless):\n", s.frames);
    frames = bench::runFrameBench(ctx, s, [](const bench::FrameCell& c) {
      std::printf("  %ux%u %-25s %7.1f fps (median %.2f ms)\n", c.resolution.width, c.resolution.height,
                  c.mode.name().c_str(), c.fps(), c.medianMs);
      std::fflush(stdout);
    });
  }
  if (!a.noBake) {
    std::printf("\nbake:\n");
    bakes = bench::runBakeBench(ctx, s, [](const bench::BakeCell& c) {
      std::printf("  %u^2 from %d view(s): %.0f ms\n", c.size, c.views, c.totalMs);
      std::fflush(stdout);
    });
  }
  std::printf("\n%s\n%s", bench::frameTable(frames).c_str(), bench::bakeTable(bakes).c_str());
  bench::writeReports(s, env, frames, bakes);
  std::printf("\nwrote %s/bench.csv, bench.json, bench.png\n", a.output.c_str());
  if (a.window) {
    std::printf("\nwindow (the viewer's swapchain, %zu frames per cell%s):\n", s.frames,
                std::getenv("DISPLAY") ? "" : ", under Xvfb");
    const auto cells = bench::runWindowBench(s.head, a.environment, s.resolutions, s.frames, frames, a.output);
    std::printf("\n%s\nwrote %s/window.csv, window.json\n", bench::windowTable(cells).c_str(), a.output.c_str());
  }
  if (a.say) {
    std::printf("\nsay (a 10 s sentence to H.264 + AAC MP4, median of 3):\n");
    std::fflush(stdout);
    const auto cells = bench::runSayBench(ctx, generic, s.head, {{640, 480}, {1280, 720}}, 3, a.output);
    const auto audio = bench::runFirstAudioBench(s.head, 3, a.output);
    bench::writeSayReports(cells, audio, env["device"].get<std::string>(), a.output);
    std::printf("\n%s\nwrote %s/say.csv, say.json\n", bench::sayTable(cells, audio).c_str(), a.output.c_str());
    runAlignment(a);
  }
  return validationExit(ctx);
}

}  // namespace

Command addBenchCommand(CLI::App& app, const GlobalOptions& global) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* sub =
      app.add_subcommand("bench", "Frame-rate and bake benchmark (the thesis's Tables 5-7, measured again)");
  sub->add_option("--head", a->head, "Baked head (default: the demo head, built on first use)");
  sub->add_option("--fap", a->fap,
                  "FAP file to play (default: the built-in talking stream, as long as the thesis's FAP file)");
  sub->add_option("-o,--output", a->output, "Directory for bench.csv, bench.json, bench.png")->capture_default_str();
  sub->add_option("--environment", a->environment, "Background image of the full scene")->capture_default_str();
  sub->add_option("--frames", a->frames, "Frames per cell")
      ->check(CLI::Range(size_t(1), size_t(1000000)))
      ->capture_default_str();
  sub->add_option("--resolutions", a->resolutions, "Comma-separated WIDTHxHEIGHT list")->capture_default_str();
  sub->add_option("--bake-sizes", a->bakeSizes, "Comma-separated map sizes")->capture_default_str();
  sub->add_option("--bake-views", a->bakeViews, "Comma-separated view counts (1-5)")->capture_default_str();
  sub->add_flag("--no-bake", a->noBake, "Skip the bake benchmark");
  sub->add_flag("--no-frames", a->noFrames, "Skip the frame-rate benchmark");
  sub->add_flag("--window", a->window,
                "Also measure the windowed rate (facestyler-viewer --bench; Xvfb without a display) beside the "
                "display's present-only ceiling and this run's headless rate");
  sub->add_flag("--say", a->say,
                "Also measure `say` (synthesis, render, readback, encode of a 10 s sentence at 640x480 and 1280x720) "
                "and the viewer's time to first audio, and the forced alignment (--align)");
  sub->add_flag("--align", a->align,
                "Measure only the forced alignment of recordings to transcripts (onset errors, viseme match, drift, "
                "speed); no GPU");
  sub->footer("Examples:\n  facestyler bench\n  facestyler bench --no-frames --bake-sizes 1024,2048 -o bench/");
  return {sub, [&global, a] { return runBench(global, *a); }};
}

}  // namespace facestyler::cli
