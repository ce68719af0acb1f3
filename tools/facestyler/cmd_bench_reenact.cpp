// facestyler bench-reenact: self-reenactment on a real talking video, the way
// the field measures head avatars — the head built from one frame (K), driven
// by the track of the whole video, every Nth frame rendered at the tracked
// pose through the video's camera over the real frame, compared inside the
// face region (tools/realism/reenact_measure.h) against the 2-D baseline.
// Writes DIR/reenact.json, DIR/pairs/NNNNN_{real,ours}.png, DIR/worst.png.
#include "commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/statistics.h"
#include "gpu/context.h"
#include "image/image_io.h"
#include "media/video_reader.h"
#include "pipeline/head_builder.h"
#include "pipeline/playable_head.h"
#include "pipeline/project_init.h"
#include "pipeline/reenact.h"
#include "progress.h"
#include "reenact_measure.h"
#include "render/talking_head.h"
#include "scene_args.h"
#include "track/video_track.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

namespace facestyler::cli {

namespace {

namespace fs = std::filesystem;

struct BenchReenactArgs {
  std::string video;
  std::string output = "facestyler-bench-reenact";
  std::optional<long long> frame;
  size_t every = 5;
  std::optional<float> focal;
  uint32_t size = 1024;
};

// The first frontal, neutral-looking frame: facing the camera (within 4
// degrees of the video's median pitch, 4 of yaw), mouth shut, eyes open.
long long chooseReference(const TrackResult& track) {
  std::vector<double> pitches;
  for (const TrackedFrame& f : track.frames)
    if (f.found) pitches.push_back(f.face.faps[47]);
  const double pitch0 = median(pitches);
  const double deg = 180.0 / 3.14159265358979 * Fapu::AU;
  long long best = -1;
  double bestScore = 1e30;
  for (size_t i = 0; i < track.frames.size(); ++i) {
    const TrackedFrame& f = track.frames[i];
    if (!f.found || f.mouthHidden) continue;
    const double yaw = std::abs(f.face.faps[48] * deg), pitch = std::abs((f.face.faps[47] - pitch0) * deg);
    const double score =
        yaw + pitch + f.face.faps[2] / 50.0 + std::max(0.0, double(f.face.faps[18] + f.face.faps[19])) / 200.0;
    if (yaw < 4.0 && pitch < 4.0 && f.face.faps[2] < 60.0 && f.face.faps[18] < 200.0 && f.face.faps[19] < 200.0)
      return static_cast<long long>(i);
    if (score < bestScore) {
      bestScore = score;
      best = static_cast<long long>(i);
    }
  }
  return best;
}

Image8 readFrame(const std::string& video, long long k, int maxSide) {
  VideoReadOptions o;
  o.maxSide = maxSide;
  VideoReader reader(video, o);
  VideoFrame f;
  while (reader.next(f))
    if (f.index == k) return f.image;
  throwFileError(ErrorKind::InvalidInput, video, "has no frame " + std::to_string(k));
}

struct Stats {
  double mean = 0.0, p10 = 0.0, worst = 0.0;
};
Stats statsOf(const std::vector<double>& v) {
  Stats s;
  if (v.empty()) return s;
  for (double x : v) s.mean += x;
  s.mean /= double(v.size());
  s.p10 = percentile(v, 0.1);
  s.worst = *std::min_element(v.begin(), v.end());
  return s;
}
nlohmann::json jsonOf(const Stats& s) { return {{"mean", s.mean}, {"p10", s.p10}, {"worst", s.worst}}; }

struct Compared {
  size_t frame = 0;
  bench::RegionFigures ours, baseline;
  bool baselineWarped = false;
};

int runBenchReenact(const GlobalOptions& global, const BenchReenactArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path dir(a.output);
  fs::create_directories(dir / "pairs");
  const GenericHead generic = makeHumanHead();
  ProgressBar bar;
  TrackOptions to;
  to.focal = a.focal;
  to.progress = [&](long long frames, long long total) {
    if (total > 0) bar.update("tracking", double(frames) / double(total));
  };

  // 1. The reference frame K, and the head built from it.
  long long k = a.frame.value_or(-1);
  if (k < 0) k = chooseReference(trackVideo(a.video, generic, buildAnimationRig(generic), to));
  if (k < 0) throwFileError(ErrorKind::InvalidInput, a.video, "no frame to build the head from");
  bar.finish();
  const fs::path photo = dir / "frame_k.png";
  saveImage(photo, readFrame(a.video, k, 0));
  InitRequest init;
  init.front = photo;
  init.output = dir / "project" / "person.fsp";
  initProject(generic, init);
  gpu::Context ctx(contextOptions(global));
  BakeRequest bake;
  bake.project = init.output;
  bake.output = dir / "head";
  bake.options.faceMapSize = a.size;
  bakeHead(ctx, generic, bake);
  const PlayableHead head = loadPlayableHead(generic, dir / "head");

  // 2. The whole video tracked in that head's rig, frame K's face its neutral.
  to.restFrame = k;
  const TrackResult track = trackVideo(a.video, head.build.shape.head, head.rig, to);
  bar.finish();
  const Landmarks68& kLandmarks = track.frames.at(size_t(k)).landmarks;
  VideoReadOptions ro;
  ro.maxSide = std::max(track.source.workWidth, track.source.workHeight);
  const Image8 kFrame = readFrame(a.video, k, ro.maxSide);

  // 3. Every Nth frame rendered at its pose, over the real frame, compared.
  TalkingHead scene(ctx, head.build.assets, head.rig, VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_D32_SFLOAT, 2);
  applySceneArgs(scene, SceneArgs{}, dir / "head");  // the photograph's own light
  VideoReader reader(a.video, ro);
  VideoFrame real;
  bool haveReal = reader.next(real);
  std::vector<Compared> compared;
  renderTrackedMattes(ctx, scene, track, a.every, [&](size_t f, const Image8& render) {
    bar.update("comparing", double(f) / double(std::max<size_t>(track.values.size(), 1)));
    const double t = double(f) / track.source.fps;
    VideoFrame next;
    while (haveReal && real.seconds + 0.5 / track.source.fps < t && reader.next(next)) real = std::move(next);
    // Frames without a face, or before the reference frame's own, are not compared.
    const TrackedFrame& tf = track.frames[std::min(f, track.frames.size() - 1)];
    if (!tf.found || static_cast<long long>(f) == k) return;
    const Image8 ours = bench::compositeOver(render, real.image);
    const std::vector<uint8_t> region = bench::faceRegion(real.image.width, real.image.height, tf.landmarks, &render);
    size_t covered = 0;
    for (uint8_t r : region) covered += r;
    if (covered < 100) return;
    // The baseline's region is the face's, whatever our head covers.
    const std::vector<uint8_t> faceOnly = bench::faceRegion(real.image.width, real.image.height, tf.landmarks, nullptr);
    Compared c;
    c.frame = f;
    c.ours = bench::compareInRegion(real.image, ours, region);
    const bench::RegionFigures still = bench::compareInRegion(real.image, kFrame, faceOnly);
    const bench::RegionFigures warped =
        bench::compareInRegion(real.image, bench::similarityWarp(kFrame, kLandmarks, tf.landmarks), faceOnly);
    c.baselineWarped = warped.psnr > still.psnr;
    c.baseline = c.baselineWarped ? warped : still;
    char name[64];
    std::snprintf(name, sizeof name, "%05zu_real.png", f);
    saveImage(dir / "pairs" / name, real.image);
    std::snprintf(name, sizeof name, "%05zu_ours.png", f);
    saveImage(dir / "pairs" / name, ours);
    compared.push_back(c);
  });
  bar.finish();
  if (compared.empty()) throwFileError(ErrorKind::InvalidInput, a.video, "no frame could be compared");

  // 4. The report, and the worst frames side by side.
  std::vector<double> psnr, ssim, bpsnr, bssim;
  nlohmann::json frames = nlohmann::json::array();
  for (const Compared& c : compared) {
    psnr.push_back(c.ours.psnr);
    ssim.push_back(c.ours.ssim);
    bpsnr.push_back(c.baseline.psnr);
    bssim.push_back(c.baseline.ssim);
    frames.push_back({{"frame", c.frame},
                      {"time", double(c.frame) / track.source.fps},
                      {"psnr", c.ours.psnr},
                      {"ssim", c.ours.ssim},
                      {"region_pixels", c.ours.pixels},
                      {"baseline_psnr", c.baseline.psnr},
                      {"baseline_ssim", c.baseline.ssim},
                      {"baseline", c.baselineWarped ? "warped" : "as is"}});
  }
  std::vector<const Compared*> worst;
  worst.reserve(compared.size());
  for (const Compared& c : compared) worst.push_back(&c);
  std::sort(worst.begin(), worst.end(),
            [](const Compared* x, const Compared* y) { return x->ours.psnr < y->ours.psnr; });
  worst.resize(std::min<size_t>(worst.size(), 6));
  const int w = track.source.workWidth, h = track.source.workHeight;
  Image8 sheet(3 * w, int(worst.size()) * h, 255);
  for (size_t row = 0; row < worst.size(); ++row) {
    char name[64];
    std::snprintf(name, sizeof name, "%05zu_real.png", worst[row]->frame);
    const Image8 r = loadImage8(dir / "pairs" / name);
    std::snprintf(name, sizeof name, "%05zu_ours.png", worst[row]->frame);
    const Image8 o = loadImage8(dir / "pairs" / name);
    const Image8 d = bench::differenceImage(r, o);
    for (int y = 0; y < h; ++y) {
      std::copy_n(r.at(0, y), size_t(w) * 4, sheet.at(0, int(row) * h + y));
      std::copy_n(o.at(0, y), size_t(w) * 4, sheet.at(w, int(row) * h + y));
      std::copy_n(d.at(0, y), size_t(w) * 4, sheet.at(2 * w, int(row) * h + y));
    }
  }
  saveImage(dir / "worst.png", sheet);
  const Stats sp = statsOf(psnr), ss = statsOf(ssim), bp = statsOf(bpsnr), bs = statsOf(bssim);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const nlohmann::json report = {
      {"video", a.video},
      {"frame_k", k},
      {"every", a.every},
      {"compared_frames", compared.size()},
      {"size", {w, h}},
      {"camera", {{"focal_px", track.camera.focalPx}}},
      {"tracked", track.summary.tracked},
      {"protocol",
       "head built from frame K alone; the whole video tracked in that head's rig; every Nth frame rendered at the "
       "tracked pose through the video's camera over the real frame; compared inside the 68 landmarks' hull (dilated "
       "by 0.2 inter-ocular distances) within the head's silhouette: PSNR over RGB, SSIM (11x11 Gaussian, sigma 1.5, "
       "mean of RGB) over the region's box with the pixels outside it equal; frame K itself not compared; baseline: "
       "per frame the better (by PSNR) of frame K as it is and warped by the landmarks' best 2-D similarity, inside "
       "the face region alone"},
      {"psnr", jsonOf(sp)},
      {"ssim", jsonOf(ss)},
      {"baseline_psnr", jsonOf(bp)},
      {"baseline_ssim", jsonOf(bs)},
      {"seconds", seconds},
      {"frames", frames},
  };
  writeFileAtomically(dir / "reenact.json", report.dump(1) + "\n");
  std::printf("%s: head from frame %lld, %zu frames compared (every %zu) at %dx%d in %.1f s\n", a.video.c_str(), k,
              compared.size(), a.every, w, h, seconds);
  std::printf("  ours:     PSNR mean %.2f dB (p10 %.2f, worst %.2f), SSIM mean %.3f (p10 %.3f)\n", sp.mean, sp.p10,
              sp.worst, ss.mean, ss.p10);
  std::printf("  baseline: PSNR mean %.2f dB (p10 %.2f, worst %.2f), SSIM mean %.3f (p10 %.3f)\n", bp.mean, bp.p10,
              bp.worst, bs.mean, bs.p10);
  std::printf("  %s/reenact.json, %s/pairs/, %s/worst.png\n", a.output.c_str(), a.output.c_str(), a.output.c_str());
  return validationExit(ctx);
}

}  // namespace

Command addBenchReenactCommand(CLI::App& app, const GlobalOptions& global) {
  auto a = std::make_shared<BenchReenactArgs>();
  CLI::App* sub = app.add_subcommand(
      "bench-reenact",
      "Self-reenactment: a head from one frame of a video re-performs the rest, compared frame by frame");
  sub->add_option("video", a->video, "A talking video (any FFmpeg reads)")->required();
  sub->add_option("-o,--output", a->output, "Folder for reenact.json, pairs/ and worst.png")->capture_default_str();
  sub->add_option("--frame", a->frame, "Build the head from this frame (default: the first frontal, neutral one)")
      ->check(CLI::Range(0LL, 100000000LL));
  sub->add_option("--every", a->every, "Compare every Nth frame")
      ->check(CLI::Range(size_t(1), size_t(10000)))
      ->capture_default_str();
  sub->add_option("--focal", a->focal, "The camera's focal length in image heights (default 1.2, a webcam's)")
      ->check(CLI::Range(0.1f, 100.0f));
  sub->add_option("--size", a->size, "Face map size of the head built")
      ->check(CLI::Range(256u, 4096u))
      ->capture_default_str();
  sub->footer("Examples:\n  facestyler bench-reenact ../shared/data/video/talk_b.mp4 -o bench/talk_b");
  return {sub, [&global, a] { return runBenchReenact(global, *a); }};
}

}  // namespace facestyler::cli
