// A video (or a webcam) to an MPEG-4 FAP stream: every frame's face tracked
// (track/face_tracker.h), the person's resting face learnt from the video
// itself, every frame's pose and expression fitted in the rig's FAP space
// (track/fap_fit.h), gaze from the pupils, and the whole filtered over time.
// The head's position and scale per frame, which FAP streams cannot carry,
// go to a sidecar (writeTrackSidecar; docs/guide/track.md).
#pragma once

#include "fap/fap_file.h"
#include "media/video_reader.h"
#include "track/fap_fit.h"
#include "track/pupil.h"

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace facestyler {

struct TrackOptions {
  std::optional<int> face;  // 1-based, left to right on the first frame with faces
  std::optional<float>
      focal;             // the camera's focal length in image heights (default 1.2: a webcam's ~60 degrees across)
  int workSide = 640;    // frames are tracked at this longer side at most (4K is scaled down)
  double start = 0.0;    // begin this far into the source (seconds; the stream's frame 0 is there)
  double seconds = 0.0;  // stop after this much of the source (0: all of it)
  double noFaceSeconds = 10.0;  // no face by then is an error
  bool gaze = true;
  // The frame whose face is the neutral one (a head built from that frame:
  // bench-reenact); default: the video's resting frames (mouth shut, eyes open).
  std::optional<long long> restFrame;
  const std::atomic<bool>* stop = nullptr;  // set: the track ends at the next frame (a webcam's end)
  // Frames read so far, and the source's length in frames when known (0 if not).
  std::function<void(long long frames, long long total)> progress;
  // Each frame as read, with its landmarks and the rigid fit's points (red
  // and green), for looking at the track: called for every Nth frame.
  std::function<void(long long frame, const Image8& overlay)> overlay;
  int overlayEvery = 25;
};

struct TrackedFrame {
  double seconds = 0.0;
  bool found = false, detected = false, foundAgain = false;
  bool mouthHidden = false;  // something over the mouth: its FAPs held
  Landmarks68 landmarks{};
  FittedFace face;                 // the fit, before the filter
  std::optional<EyeLook> eyes[2];  // the image's left eye (the person's right), then the other
};

struct TrackSummary {
  long long frames = 0, tracked = 0, lost = 0, foundAgain = 0, detections = 0, mouthHidden = 0;
  long long skippedPackets = 0;
  double wallSeconds = 0.0;
};

struct TrackResult {
  VideoSourceInfo source;
  TrackCamera camera;
  FapStream stream;                       // at the source's (average) rate, evenly
  std::vector<FapValues> values;          // the stream's frames as values (filtered)
  std::vector<glm::vec3> translations;    // per stream frame, camera space, metres (filtered)
  std::vector<TrackedFrame> frames;       // per source frame, as read
  std::vector<glm::vec3> neutralOffsets;  // the person's resting face against the rig's
  TrackSummary summary;
  double filterDelaySeconds = 0.0;
  std::vector<std::string> notes;
};

// The FAPs a track writes.
const std::vector<int>& trackedFaps();

// Throws Error naming `source`: no video stream, no frames, or no face in the
// first options.noFaceSeconds ("no face in the first 10 s of FILE").
TrackResult trackVideo(const std::string& source, const GenericHead& head, const AnimationRig& rig,
                       const TrackOptions& options = {});

// The sidecar (JSON, written atomically): the camera, the filter, the summary,
// and per stream frame the source time, whether a face was seen, the head's
// translation and its scale in pixels per metre.
void writeTrackSidecar(const std::filesystem::path& path, const TrackResult& result, const std::string& sourceName);

}  // namespace facestyler
