#include "track/video_track.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/statistics.h"
#include "track/internal/face_tracker.h"
#include "track/internal/frame_fit.h"
#include "track/internal/stream_shaper.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

namespace facestyler {

namespace {

float innerLipGap(const Landmarks68& lm) {
  const float iod = glm::length(0.5f * (lm[42] + lm[45]) - 0.5f * (lm[36] + lm[39]));
  return (glm::length(lm[62] - lm[66]) + glm::length(lm[61] - lm[67]) + glm::length(lm[63] - lm[65])) /
         (3.0f * std::max(iod, 1.0f));
}

void drawMarks(Image8& image, const std::vector<glm::vec2>& points, glm::ivec3 colour) {
  for (const glm::vec2& p : points)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = int(p.x) + dx, y = int(p.y) + dy;
        if (x < 0 || y < 0 || x >= image.width || y >= image.height) continue;
        uint8_t* px = image.at(x, y);
        px[0] = uint8_t(colour.r);
        px[1] = uint8_t(colour.g);
        px[2] = uint8_t(colour.b);
      }
}

// Pass 1: every frame's landmarks and a rigid fit (the pose alone).
void readFrames(const std::string& source, const FapFitter& fitter, const TrackOptions& o, TrackResult& out) {
  VideoReadOptions ro;
  ro.maxSide = o.workSide;
  VideoReader reader(source, ro);
  out.source = reader.info();
  out.camera = track_internal::cameraFor(out.source, o.focal);
  LandmarkModel model;
  FaceTracker tracker(model, {o.face, 6});
  std::optional<FittedFace> last;
  VideoFrame frame;
  const long long total =
      o.seconds > 0 ? std::llround(o.seconds * out.source.fps) : (out.source.live ? 0 : out.source.frameCountEstimate);
  bool anyFace = false;
  while (!(o.stop && o.stop->load()) && reader.next(frame)) {
    if (frame.seconds + 0.5 / out.source.fps < o.start) continue;  // decoded, not tracked
    frame.seconds -= o.start;
    if (o.seconds > 0 && frame.seconds >= o.seconds) break;
    const GreyImage grey = greyImage(frame.image);
    TrackedFrame t = track_internal::fitFrame(tracker, fitter, grey, out.camera, last, true, o.gaze, source);
    t.seconds = frame.seconds;
    if (o.overlay && frame.index % std::max(1, o.overlayEvery) == 0) {
      Image8 image = frame.image;
      if (t.found) {
        drawMarks(image, std::vector<glm::vec2>(t.landmarks.begin(), t.landmarks.end()), {255, 40, 40});
        drawMarks(image, fitter.project(t.face, out.camera), {40, 255, 40});
      }
      o.overlay(frame.index, image);
    }
    anyFace = anyFace || t.found;
    if (!anyFace && frame.seconds >= o.noFaceSeconds)
      throwFileError(ErrorKind::InvalidInput, source,
                     "no face in the first " + std::to_string(int(o.noFaceSeconds)) + " s of the video");
    out.frames.push_back(t);
    if (o.progress) o.progress(static_cast<long long>(out.frames.size()), total);
  }
  out.summary.detections = tracker.detections();
  out.summary.skippedPackets = reader.skippedPackets();
  if (out.frames.empty()) throwFileError(ErrorKind::InvalidInput, source, "holds no video frames");
  if (!anyFace)
    throwFileError(ErrorKind::InvalidInput, source, "no face in its " + std::to_string(out.frames.size()) + " frames");
}

// The person's resting face: the median, over frames with the mouth shut and
// the eyes open near the median pose, of what the rig's neutral misses by.
std::vector<glm::vec3> learnNeutral(FapFitter& fitter, TrackResult& r, std::optional<long long> restFrame,
                                    std::vector<size_t>& restFrames) {
  std::vector<size_t> found;
  std::vector<float> gaps, openings;
  for (size_t i = 0; i < r.frames.size(); ++i)
    if (r.frames[i].found) {
      found.push_back(i);
      gaps.push_back(innerLipGap(r.frames[i].landmarks));
      const auto& e = r.frames[i].eyes;
      openings.push_back(e[0] && e[1] ? 0.5f * (e[0]->opening + e[1]->opening) : 0.0f);
    }
  std::vector<float> sortedGaps = gaps, sortedOpen = openings;
  std::sort(sortedGaps.begin(), sortedGaps.end());
  std::sort(sortedOpen.begin(), sortedOpen.end());
  const float gapLimit = sortedGaps[std::min(sortedGaps.size() - 1, sortedGaps.size() * 3 / 10)];
  const float openLimit = 0.8f * sortedOpen[sortedOpen.size() / 2];
  std::vector<size_t> rest;
  for (size_t k = 0; k < found.size(); ++k)
    if (gaps[k] <= gapLimit && openings[k] >= openLimit) rest.push_back(found[k]);
  if (rest.size() < 5) rest = found;
  if (restFrame) {  // the given frame and its neighbours, where a face was found
    rest.clear();
    for (long long i = *restFrame - 2; i <= *restFrame + 2; ++i)
      if (i >= 0 && size_t(i) < r.frames.size() && r.frames[size_t(i)].found) rest.push_back(size_t(i));
    if (rest.empty())
      throw Error(ErrorKind::InvalidInput, "no face in frame " + std::to_string(*restFrame) + ", the neutral one");
  }
  // At most 200 frames, evenly spread.
  if (rest.size() > 200) {
    std::vector<size_t> spread;
    for (size_t k = 0; k < 200; ++k) spread.push_back(rest[k * rest.size() / 200]);
    rest = spread;
  }
  std::vector<double> left, right;
  for (size_t i : found) {
    left.push_back(facingOpening(eyeOpening(r.frames[i].landmarks, 42), r.frames[i].face));
    right.push_back(facingOpening(eyeOpening(r.frames[i].landmarks, 36), r.frames[i].face));
  }
  // Open eyes: the upper quartile (blinks, however many, are the lower part).
  // Shut: the lowest percent, where the video blinks at all (the landmarks
  // never meet: a shut eye keeps a fifth to three quarters of the opening).
  auto shut = [](const std::vector<double>& v) {
    const double open = percentile(v, 0.75);
    return std::clamp(percentile(v, 0.01), 0.2 * open, 0.75 * open);
  };
  fitter.setNeutralEyeOpening(float(percentile(left, 0.75)), float(percentile(right, 0.75)), float(shut(left)),
                              float(shut(right)));
  std::vector<glm::vec3> offsets(fitter.pointCount(), glm::vec3(0.0f));
  for (int round = 0; round < 2; ++round) {
    std::vector<std::pair<const Landmarks68*, const FittedFace*>> frames;
    for (size_t i : rest) {
      TrackedFrame& f = r.frames[i];
      f.face = fitter.fit(f.landmarks, r.camera, &f.face, true);
      frames.emplace_back(&f.landmarks, &f.face);
    }
    const std::vector<glm::vec3> miss = track_internal::medianResiduals(fitter, r.camera, frames);
    for (size_t p = 0; p < offsets.size(); ++p) offsets[p] += miss[p];
    fitter.setNeutralOffsets(offsets);
  }
  restFrames = rest;
  return offsets;
}

// The resting face plays as neutral: what the fit still gives the resting
// frames (a shape the rig's FAPs can mimic) is taken off every frame.
void zeroAtRest(TrackResult& r, const std::vector<size_t>& rest) {
  for (int n : fittedExpressionFaps()) {
    if (n >= 19 && n <= 22) continue;  // the lids are measured against the open eye already
    std::vector<double> v;
    for (size_t i : rest)
      if (r.frames[i].found) v.push_back(r.frames[i].face.faps[size_t(n - 1)]);
    if (v.empty()) continue;
    const float m = float(median(v));
    for (TrackedFrame& f : r.frames)
      if (f.found) {
        float& x = f.face.faps[size_t(n - 1)];
        x = n == 3 ? std::max(0.0f, x - m) : x - m;  // the jaw does not close past shut
      }
  }
}

// Pass 2: pose and expression per frame; mouth points a hand covers held.
void fitFrames(const FapFitter& fitter, TrackResult& r) {
  std::optional<FittedFace> last;
  std::vector<double> mouthErrors;
  for (TrackedFrame& f : r.frames) {
    if (!f.found) {
      last.reset();
      continue;
    }
    f.face = fitter.fit(f.landmarks, r.camera, last ? &*last : &f.face);
    last = f.face;
    mouthErrors.push_back(f.face.mouthError);
  }
  if (mouthErrors.empty()) return;
  const float typical = float(median(mouthErrors));
  const float hidden = std::max(3.0f * typical, 0.06f);
  for (TrackedFrame& f : r.frames)
    if (f.found && f.face.mouthError > hidden) {
      f.mouthHidden = true;
      ++r.summary.mouthHidden;
    }
}

// Blinks: each eye's opening over the open eye of the second round it (its
// upper quartile within half a second either side), which follows the slow
// change a turn or a nod makes and not a blink; a shut eye is the video's
// typical blink (the median of the deepest frames of its dips), since the
// landmarks of a shut eye never quite meet.
void addBlinks(TrackResult& r) {
  const long half = std::max(3L, std::lround(0.5 * r.source.fps));
  const long count = long(r.frames.size());
  for (int eye = 0; eye < 2; ++eye) {
    const int first = eye == 0 ? 42 : 36;  // the person's left eye first (FAP 19), then the right (20)
    std::vector<double> opening(r.frames.size(), -1.0), ratio(r.frames.size(), -1.0);
    for (size_t i = 0; i < r.frames.size(); ++i)
      if (r.frames[i].found) opening[i] = facingOpening(eyeOpening(r.frames[i].landmarks, first), r.frames[i].face);
    for (long i = 0; i < count; ++i) {
      if (opening[size_t(i)] < 0.0) continue;
      std::vector<double> near;
      for (long j = std::max(0L, i - half); j <= std::min(count - 1, i + half); ++j)
        if (opening[size_t(j)] >= 0.0) near.push_back(opening[size_t(j)]);
      ratio[size_t(i)] = opening[size_t(i)] / std::max(percentile(near, 0.75), 1e-3);
    }
    std::vector<double> dips;
    for (long i = 0; i < count; ++i) {
      const double q = ratio[size_t(i)];
      if (q < 0.0 || q > 0.85) continue;
      bool lowest = true;
      for (long j = std::max(0L, i - 3); j <= std::min(count - 1, i + 3) && lowest; ++j)
        if (j != i && ratio[size_t(j)] >= 0.0 && ratio[size_t(j)] < q) lowest = false;
      if (lowest) dips.push_back(q);
    }
    const double shut = dips.size() >= 3 ? std::clamp(median(dips), 0.2, 0.75) : 0.5;
    for (size_t i = 0; i < r.frames.size(); ++i)
      if (ratio[i] >= 0.0)
        r.frames[i].face.faps[18 + size_t(eye)] =
            float(std::clamp((1.0 - ratio[i]) / (1.0 - shut) * 1024.0, -300.0, 1100.0));
  }
}

// Gaze: the pupils' places against their median (looking at the camera).
void addGaze(TrackResult& r) {
  std::vector<double> across, down;
  for (const TrackedFrame& f : r.frames)
    for (const auto& e : f.eyes)
      if (e) {
        across.push_back(e->across);
        down.push_back(e->down);
      }
  if (across.size() < 10) return;
  const float a0 = float(median(across)), d0 = float(median(down));
  for (TrackedFrame& f : r.frames) {
    float a = 0.0f, d = 0.0f;
    int n = 0;
    for (const auto& e : f.eyes)
      if (e) {
        a += e->across - a0;
        d += e->down - d0;
        ++n;
      }
    if (!n) continue;
    const float yaw = track_internal::gazeAngle(a / float(n)), pitch = track_internal::gazeAngle(d / float(n));
    f.face.faps[22] = f.face.faps[23] = yaw;
    f.face.faps[24] = f.face.faps[25] = pitch;
  }
}

// The stream at an even rate, filtered; lost faces held, then relaxed.
void buildStream(TrackResult& r) {
  const double fps = r.source.fps;
  const double end = r.frames.back().seconds;
  const size_t count = size_t(std::floor(end * fps + 1e-6)) + 1;
  track_internal::StreamShaper shaper;
  r.filterDelaySeconds = track_internal::StreamShaper::restDelay();
  r.stream.fps = fps;
  r.stream.name = "facestyler-track";
  size_t src = 0;
  for (size_t k = 0; k < count; ++k) {
    const double t = double(k) / fps;
    while (src + 1 < r.frames.size() && std::abs(r.frames[src + 1].seconds - t) <= std::abs(r.frames[src].seconds - t))
      ++src;
    FapValues out{};
    glm::vec3 move(0.0f);
    shaper.step(r.frames[src], t, 1.0 / fps, out, move);
    r.stream.frames.push_back(track_internal::StreamShaper::frameOf(static_cast<long long>(k), out));
    r.values.push_back(out);
    r.translations.push_back(move);
  }
}

}  // namespace

const std::vector<int>& trackedFaps() {
  static const std::vector<int> numbers = [] {
    std::vector<int> n = fittedExpressionFaps();
    for (int f : {23, 24, 25, 26, 48, 49, 50}) n.push_back(f);
    std::sort(n.begin(), n.end());
    return n;
  }();
  return numbers;
}

TrackResult trackVideo(const std::string& source, const GenericHead& head, const AnimationRig& rig,
                       const TrackOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  FapFitter fitter(head, rig);
  TrackResult r;
  readFrames(source, fitter, options, r);
  std::vector<size_t> rest;
  r.neutralOffsets = learnNeutral(fitter, r, options.restFrame, rest);
  fitFrames(fitter, r);
  zeroAtRest(r, rest);
  addBlinks(r);
  if (options.gaze) addGaze(r);
  buildStream(r);
  TrackSummary& s = r.summary;
  s.frames = static_cast<long long>(r.frames.size());
  bool was = false, ever = false;
  for (const TrackedFrame& f : r.frames) {
    s.tracked += f.found;
    if (ever && was && !f.found) ++s.lost;
    if (ever && !was && f.found) ++s.foundAgain;
    ever = ever || f.found;
    was = f.found;
  }
  if (s.skippedPackets)
    r.notes.push_back(source + ": " + std::to_string(s.skippedPackets) + " corrupt packets skipped");
  s.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

void writeTrackSidecar(const std::filesystem::path& path, const TrackResult& r, const std::string& sourceName) {
  using nlohmann::json;
  json frames = json::array();
  size_t src = 0;
  for (size_t k = 0; k < r.stream.frames.size(); ++k) {
    const double t = double(k) / r.source.fps;
    while (src + 1 < r.frames.size() && std::abs(r.frames[src + 1].seconds - t) <= std::abs(r.frames[src].seconds - t))
      ++src;
    const TrackedFrame& f = r.frames[src];
    const glm::vec3& m = r.translations[k];
    json j = {{"time", std::round(f.seconds * 1e4) / 1e4},
              {"face", f.found},
              {"translation", {m.x, m.y, m.z}},
              {"pixels_per_metre", m.z > 0 ? r.camera.focalPx / m.z : 0.0f}};
    if (f.mouthHidden) j["mouth_hidden"] = true;
    frames.push_back(j);
  }
  const TrackSummary& s = r.summary;
  const json doc = {
      {"format", "facestyler-track"},
      {"version", 1},
      {"source", sourceName},
      {"fps", r.source.fps},
      {"width", r.source.workWidth},
      {"height", r.source.workHeight},
      {"source_width", r.source.width},
      {"source_height", r.source.height},
      {"camera", {{"focal_px", r.camera.focalPx}, {"centre", {r.camera.centre.x, r.camera.centre.y}}}},
      {"filter",
       {{"kind", "one-euro"},
        {"min_cutoff_hz", track_internal::kFilter.minCutoff},
        {"lids_cutoff_hz", track_internal::kLidCutoff},
        {"delay_s", r.filterDelaySeconds}}},
      {"summary",
       {{"frames", s.frames},
        {"tracked", s.tracked},
        {"lost", s.lost},
        {"found_again", s.foundAgain},
        {"detector_runs", s.detections},
        {"mouth_hidden", s.mouthHidden},
        {"skipped_packets", s.skippedPackets}}},
      {"frames", frames},
  };
  writeFileAtomically(path, doc.dump(1) + "\n");
}

}  // namespace facestyler
