#include "track/live_tracker.h"

#include "core/error.h"
#include "core/statistics.h"
#include "track/internal/face_tracker.h"
#include "track/internal/frame_fit.h"
#include "track/internal/stream_shaper.h"

#include <algorithm>
#include <atomic>
#include <deque>
#include <mutex>
#include <thread>

namespace facestyler {

namespace {
constexpr size_t kCalibrationFrames = 25;  // the first second with a face (at 25 fps) gives the resting face
constexpr size_t kGazeWindow = 50;         // pupils' medians over the last two seconds
}  // namespace

struct LiveTracker::State {
  std::unique_ptr<VideoReader> reader;
  std::string source;
  const GenericHead& head;
  const AnimationRig& rig;
  TrackOptions options;
  std::atomic<bool> stopping{false}, running{true};
  mutable std::mutex mutex;
  LivePose latest;
  FapStream stream;
  std::string error;
  long long applied = -1;
  std::vector<double> delaysMs;
  std::thread thread;

  State(const GenericHead& h, const AnimationRig& r) : head(h), rig(r) {}
  void run();
};

void LiveTracker::State::run() {
  try {
    const VideoSourceInfo& info = reader->info();
    FapFitter fitter(head, rig);
    const TrackCamera camera = track_internal::cameraFor(info, options.focal);
    LandmarkModel model;
    FaceTracker tracker(model, {options.face, 6});
    track_internal::StreamShaper shaper;
    std::optional<FittedFace> last;
    std::vector<std::pair<Landmarks68, FittedFace>> calibration;
    bool calibrated = false;
    std::deque<double> across, down;
    const auto start = std::chrono::steady_clock::now();
    double lastSeconds = 0.0;
    VideoFrame frame;
    while (!stopping.load() && reader->next(frame)) {
      if (!info.live) {  // a file at its own rate
        const auto due = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                     std::chrono::duration<double>(frame.seconds));
        std::this_thread::sleep_until(due);
      }
      const auto arrived = std::chrono::steady_clock::now();
      if (options.seconds > 0 && frame.seconds >= options.seconds) break;
      const GreyImage grey = greyImage(frame.image);
      TrackedFrame t = track_internal::fitFrame(tracker, fitter, grey, camera, last, !calibrated, options.gaze, source);
      t.seconds = frame.seconds;
      if (t.found && !calibrated) {
        calibration.emplace_back(t.landmarks, t.face);
        if (calibration.size() >= kCalibrationFrames) {
          // The resting face: the median of what the rig misses by, as offline.
          std::vector<std::pair<const Landmarks68*, const FittedFace*>> frames;
          std::vector<double> left, right;
          for (const auto& [lm, f] : calibration) {
            frames.emplace_back(&lm, &f);
            left.push_back(facingOpening(eyeOpening(lm, 42), f));
            right.push_back(facingOpening(eyeOpening(lm, 36), f));
          }
          fitter.setNeutralOffsets(track_internal::medianResiduals(fitter, camera, frames));
          const float l = float(percentile(left, 0.75)), r = float(percentile(right, 0.75));
          fitter.setNeutralEyeOpening(l, r, 0.5f * l, 0.5f * r);
          calibrated = true;
        }
      }
      // Gaze against the pupils' recent medians.
      if (t.found && options.gaze) {
        float a = 0.0f, d = 0.0f;
        int n = 0;
        for (const auto& e : t.eyes)
          if (e) {
            across.push_back(e->across);
            down.push_back(e->down);
            a += e->across;
            d += e->down;
            ++n;
          }
        while (across.size() > kGazeWindow) {
          across.pop_front();
          down.pop_front();
        }
        if (n && across.size() >= 10) {
          const float a0 = float(median({across.begin(), across.end()})),
                      d0 = float(median({down.begin(), down.end()}));
          t.face.faps[22] = t.face.faps[23] = track_internal::gazeAngle(a / float(n) - a0);
          t.face.faps[24] = t.face.faps[25] = track_internal::gazeAngle(d / float(n) - d0);
        }
      }
      LivePose pose;
      shaper.step(t, frame.seconds, std::max(frame.seconds - lastSeconds, 1e-3), pose.values, pose.translation);
      lastSeconds = frame.seconds;
      pose.face = t.found;
      pose.frame = frame.index;
      pose.arrived = arrived;
      std::lock_guard lock(mutex);
      latest = pose;
      stream.frames.push_back(
          track_internal::StreamShaper::frameOf(static_cast<long long>(stream.frames.size()), pose.values));
    }
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex);
    error = e.what();
  }
  running.store(false);
}

LiveTracker::LiveTracker(const std::string& source, const GenericHead& head, const AnimationRig& rig,
                         const TrackOptions& options)
    : state_(std::make_unique<State>(head, rig)) {
  VideoReadOptions ro;
  ro.maxSide = options.workSide;
  state_->reader = std::make_unique<VideoReader>(source, ro);
  state_->source = source;
  state_->options = options;
  state_->stream.fps = state_->reader->info().fps;
  state_->stream.name = "facestyler-track";
  state_->thread = std::thread([s = state_.get()] { s->run(); });
}

LiveTracker::~LiveTracker() {
  stop();
  if (state_->thread.joinable()) state_->thread.join();
}

LivePose LiveTracker::latest() const {
  std::lock_guard lock(state_->mutex);
  return state_->latest;
}
void LiveTracker::applyTo(FapValues& values) {
  std::lock_guard lock(state_->mutex);
  const LivePose& pose = state_->latest;
  if (pose.frame < 0) return;
  for (int n : trackedFaps()) values[size_t(n - 1)] = pose.values[size_t(n - 1)];
  if (pose.frame != state_->applied) {
    state_->applied = pose.frame;
    state_->delaysMs.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - pose.arrived).count());
  }
}

std::vector<double> LiveTracker::delaysMs() const {
  std::lock_guard lock(state_->mutex);
  return state_->delaysMs;
}

const VideoSourceInfo& LiveTracker::source() const { return state_->reader->info(); }
bool LiveTracker::running() const { return state_->running.load(); }
void LiveTracker::stop() { state_->stopping.store(true); }
std::string LiveTracker::error() const {
  std::lock_guard lock(state_->mutex);
  return state_->error;
}
FapStream LiveTracker::stream() const {
  std::lock_guard lock(state_->mutex);
  return state_->stream;
}
long long LiveTracker::framesTracked() const {
  std::lock_guard lock(state_->mutex);
  return static_cast<long long>(state_->stream.frames.size());
}

}  // namespace facestyler
