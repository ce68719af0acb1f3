#include "track_live.h"

#include "commands.h"
#include "core/program.h"
#include "core/error.h"
#include "core/statistics.h"
#include "fap/fap_file.h"

#include <cstdio>
#include <filesystem>

namespace facestyler::cli {

void addTrackOptions(CLI::App* sub, std::string& track, std::string& trackOut, std::optional<float>& focal) {
  sub->add_option("--track", track,
                  "Puppeteer the head from a face: a webcam (v4l2:/dev/video0), a generated source (lavfi:...) or a "
                  "video file played at its own rate");
  sub->add_option("--track-out", trackOut, "With --track: write the tracked FAP stream here when the track ends")
      ->check([](const std::string& p) {
        return std::filesystem::path(p).extension() == ".fap" ? std::string()
                                                              : p + ": the FAP stream's name must end in .fap";
      });
  sub->add_option("--focal", focal, "With --track: the camera's focal length in image heights (default 1.2)")
      ->check(CLI::Range(0.1f, 100.0f));
}

void finishTrack(LiveTracker& tracker, const std::string& source, const std::string& out) {
  tracker.stop();
  const std::string error = tracker.error();
  if (!error.empty()) program().noteNow("the track stopped: " + error);  // an event of the live session
  const FapStream stream = tracker.stream();
  const std::vector<double> d = tracker.delaysMs();
  std::fprintf(
      stderr,
      "facestyler: track of %s: %zu frames; %zu drawn, delay from arrival to the head drawn p50 %.1f ms, p95 %.1f ms\n",
      source.c_str(), stream.frames.size(), d.size(), percentile(d, 0.5), percentile(d, 0.95));
  if (!out.empty()) {
    if (stream.frames.empty()) throwFileError(ErrorKind::InvalidInput, out, "no frame was tracked: nothing written");
    writeFap(out, stream);
  }
}

}  // namespace facestyler::cli
