#include "live/fap_feed.h"

#include "core/error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace facestyler::live {

namespace {

constexpr double kHoldSeconds = 0.2, kFadeInSeconds = 0.06, kFadeSeconds = 0.15;
constexpr size_t kMaxQueued = 25 * 600;  // ten minutes at 25 fps waiting

// The first line that is neither blank nor a comment, split at spaces.
std::vector<std::string> firstLine(std::string_view text) {
  std::istringstream in{std::string(text)};
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::vector<std::string> out;
    for (std::string w; words >> w;) out.push_back(w);
    if (!out.empty() && out[0][0] != '#') return out;
  }
  return {};
}

size_t contentLines(std::string_view text) {
  std::istringstream in{std::string(text)};
  size_t n = 0;
  for (std::string line; std::getline(in, line);) {
    const size_t at = line.find_first_not_of(" \t\r");
    if (at != std::string::npos && line[at] != '#') ++n;
  }
  return n;
}

}  // namespace

void FapFeed::push(std::string_view text, const std::string& source, const std::string& tag, double seconds) {
  FapStream stream;
  if (firstLine(text).size() == 4) {  // a header: a whole file
    stream = parseFap(text, source);
  } else {
    const size_t lines = contentLines(text);
    if (lines == 0 || lines % 2 != 0)
      throw Error(ErrorKind::Format, source + ": FAP frames come as pairs of lines (a mask, then its values); " +
                                         std::to_string(lines) + " line(s)");
    std::ostringstream header;
    header << "2.1 control " << fps_ << " " << lines / 2 << "\n";
    stream = parseFap(header.str() + std::string(text), source);
  }
  if (stream.frames.empty()) throw Error(ErrorKind::Format, source + ": no frames");
  if (frames_.size() + stream.frames.size() > kMaxQueued)
    throw Error(ErrorKind::Limit, source + ": " + std::to_string(frames_.size()) +
                                      " FAP frames wait already; at most " + std::to_string(kMaxQueued));
  fps_ = stream.fps > 0 ? stream.fps : fps_;
  // After what waits; or now, if that has played (a late message does not rush to catch up).
  double due = std::max(lastDue_ + 1.0 / fps_, seconds);
  for (size_t i = 0; i < stream.frames.size(); ++i) {
    Timed t{stream.frames[i], due, i + 1 == stream.frames.size() ? tag : std::string()};
    frames_.push_back(std::move(t));
    lastDue_ = due;
    due += 1.0 / fps_;
  }
}

void FapFeed::apply(FapValues& v, double seconds) {
  const double dt = lastApply_ < 0 ? 0.0 : std::max(0.0, seconds - lastApply_);
  lastApply_ = seconds;
  bool shown = false;
  while (!frames_.empty() && frames_.front().due <= seconds) {
    const Timed& t = frames_.front();
    shown_ = expandFrame(t.frame, state_);
    for (size_t i = 0; i < kFapCount; ++i)
      if (t.frame.mask[i] || shown_[i] != 0.0f) set_[i] = true;
    if (!t.tag.empty()) finished_.push_back(t.tag);
    frames_.pop_front();
    shown = true;
  }
  if (shown) lastShown_ = seconds;
  const bool active = lastShown_ >= 0.0 && (!frames_.empty() || seconds - lastShown_ < kHoldSeconds);
  weight_ = active ? std::min(1.0f, std::max(weight_ + float(dt / kFadeInSeconds), 0.34f))
                   : std::max(0.0f, weight_ - float(dt / kFadeSeconds));
  if (weight_ <= 0.0f && !active) {
    state_ = {}, shown_ = {}, set_ = {};
    lastShown_ = -1.0;
    return;
  }
  for (size_t i = 0; i < kFapCount; ++i)
    if (set_[i]) v[i] += (shown_[i] - v[i]) * weight_;
}

std::vector<std::string> FapFeed::takeFinished() {
  std::vector<std::string> out;
  out.swap(finished_);
  return out;
}

}  // namespace facestyler::live
