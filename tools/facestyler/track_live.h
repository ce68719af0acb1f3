// --track SOURCE for facestyler serve: the options, and at the end the delay
// from a frame's arrival to the head drawn with it and the FAP file written
// whole (the viewer has its own twin: viewer/main.cpp).
#pragma once

#include "track/live_tracker.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace facestyler::cli {

void addTrackOptions(CLI::App* sub, std::string& track, std::string& trackOut, std::optional<float>& focal);

// Stops the track, says how it went (frames, the delay's p50 and p95, a
// source that failed), and writes `out` (a FAP file, atomically) if given.
void finishTrack(LiveTracker& tracker, const std::string& source, const std::string& out);

}  // namespace facestyler::cli
