#include "fap/fap_file.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "project/text_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace facestyler {
namespace {

struct Line {
  int number = 0;
  std::vector<std::string_view> tokens;
};

// The non-blank, non-comment lines of a FAP text one at a time, split on
// spaces and tabs (CR tolerated): only the current line's fields are held, and
// a line with more than `maxFields` (no FAP line has more than 77) is refused
// as soon as it is met, so memory follows the frames, not the bytes.
class LineCursor {
 public:
  LineCursor(std::string_view text, const std::string& fileName) : text_(text), file_(fileName) {}

  bool next(Line& l, size_t maxFields) {
    while (pos_ <= text_.size() && !done_) {
      size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view line = text_.substr(pos_, end - pos_);
      ++number_;
      pos_ = end + 1;
      done_ = end == text_.size();
      if (const size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
      l.number = number_;
      l.tokens.clear();
      size_t i = 0;
      while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
        size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
        if (j > i) {
          if (l.tokens.size() == maxFields)
            throw Error(ErrorKind::Format, file_ + ":" + std::to_string(number_) + ": more than " +
                                               std::to_string(maxFields) + " fields on one line");
          l.tokens.push_back(line.substr(i, j - i));
        }
        i = j;
      }
      if (!l.tokens.empty()) return true;
    }
    return false;
  }

  int lastLine() const { return std::max(number_, 1); }
  // Lines left at most (for reserving frames): the newlines after the cursor.
  size_t linesLeftAtMost() const { return pos_ >= text_.size() ? 0 : size_t(std::count(text_.begin() + std::ptrdiff_t(pos_), text_.end(), '\n')) + 1; }

 private:
  std::string_view text_;
  const std::string& file_;
  size_t pos_ = 0;
  int number_ = 0;
  bool done_ = false;
};

constexpr size_t kMaxHeaderFields = 64;
constexpr size_t kMaxFrameFields = 80;  // a value line: frame number + 4 + 6 + 66 = 77

bool toNumber(std::string_view t, double& out) {
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  return ec == std::errc() && ptr == t.data() + t.size() && std::isfinite(out);
}

}  // namespace

FapStream parseFap(std::string_view text, const std::string& fileName, const FapLimits& limits) {
  auto fail = [&](int line, const std::string& what) -> void {
    throw Error(ErrorKind::Format, fileName + ":" + std::to_string(line) + ": " + what);
  };
  if (text.size() > limits.maxBytes) throwFileError(ErrorKind::Limit, fileName, "FAP file is too large");
  LineCursor cursor(text, fileName);
  Line h;
  if (!cursor.next(h, kMaxHeaderFields))
    throw Error(ErrorKind::Format, fileName + ":" + std::to_string(cursor.lastLine()) + ": the file ends before its header (empty FAP file)");

  FapStream s;
  if (h.tokens.size() < 4) fail(h.number, "header must be 'version name fps frames'");
  double fps = 0, frames = 0;
  if (!toNumber(h.tokens[h.tokens.size() - 2], fps) || fps <= 0.0 || fps > 1000.0)
    fail(h.number, "frame rate '" + std::string(h.tokens[h.tokens.size() - 2]) + "' must be a number in (0, 1000]");
  if (!toNumber(h.tokens.back(), frames) || frames < 0 || frames != std::floor(frames))
    fail(h.number, "frame count '" + std::string(h.tokens.back()) + "' must be a whole number");
  if (frames > double(limits.maxFrames))
    fail(h.number, "frame count " + std::string(h.tokens.back()) + " exceeds the limit of " +
                       std::to_string(limits.maxFrames));
  s.version = std::string(h.tokens[0]);
  s.name.clear();
  for (size_t i = 1; i + 2 < h.tokens.size(); ++i) s.name += (s.name.empty() ? "" : " ") + std::string(h.tokens[i]);
  s.fps = fps;
  const auto declared = size_t(frames);
  s.frames.reserve(std::min<size_t>(declared, (cursor.linesLeftAtMost() + 1) / 2));

  Line maskLine, valueLine;
  while (cursor.next(maskLine, kMaxFrameFields)) {
    if (s.frames.size() >= declared)
      fail(maskLine.number, "more frames than the " + std::to_string(declared) + " the header declares");
    FapFrame f;
    if (maskLine.tokens.size() != kFapCount)
      fail(maskLine.number, "mask line must have 68 flags, found " + std::to_string(maskLine.tokens.size()));
    size_t expected = 1;
    for (size_t k = 0; k < kFapCount; ++k) {
      const std::string_view t = maskLine.tokens[k];
      if (t != "0" && t != "1") fail(maskLine.number, "mask flag " + std::to_string(k + 1) + " is '" + std::string(t) + "', not 0 or 1");
      f.mask[k] = t == "1";
      if (f.mask[k]) expected += k == 0 ? 4 : k == 1 ? 6 : 1;
    }
    if (!cursor.next(valueLine, kMaxFrameFields)) fail(maskLine.number, "file ends after a mask line (truncated: no values)");
    std::vector<double> v;
    v.reserve(valueLine.tokens.size());
    for (std::string_view t : valueLine.tokens) {
      double x = 0;
      if (!toNumber(t, x)) fail(valueLine.number, "'" + std::string(t) + "' is not a number");
      if (std::abs(x) > 2147483647.0) fail(valueLine.number, "value " + std::string(t) + " is out of range");
      v.push_back(x);
    }
    const size_t full = 1 + 4 + 6 + (kFapCount - 2);
    const bool allFaps = v.size() == full && expected != full;
    if (v.size() != expected && !allFaps)
      fail(valueLine.number, "expected " + std::to_string(expected) + " numbers (frame number and the masked FAPs), found " +
                                 std::to_string(v.size()));
    if (v[0] != std::floor(v[0])) fail(valueLine.number, "frame number must be a whole number");
    f.number = static_cast<long long>(v[0]);
    size_t at = 1;
    for (size_t k = 0; k < kFapCount; ++k) {
      const bool take = f.mask[k];
      const size_t n = k == 0 ? 4 : k == 1 ? 6 : 1;
      if (!take && !allFaps) continue;
      if (take) {
        auto iv = [&](size_t j) { return int(std::lround(v[at + j])); };
        if (k == 0) {
          f.viseme = {iv(0), iv(1), iv(2), true};
          if (f.viseme.select1 < 0 || f.viseme.select1 > 14 || f.viseme.select2 < 0 || f.viseme.select2 > 14)
            fail(valueLine.number, "viseme select must be 0..14");
        } else if (k == 1) {
          f.expression = {iv(0), iv(1), iv(2), iv(3), iv(4) != 0, true};
          if (f.expression.select1 < 0 || f.expression.select1 > 6 || f.expression.select2 < 0 || f.expression.select2 > 6)
            fail(valueLine.number, "expression select must be 0..6");
        } else {
          f.value[k] = int32_t(std::lround(v[at]));
        }
      }
      at += n;
    }
    s.frames.push_back(f);
  }
  if (s.frames.size() != declared)
    throw Error(ErrorKind::Format, fileName + ":" + std::to_string(cursor.lastLine()) + ": the file ends here; the header (line " +
                                       std::to_string(h.number) + ") declares " + std::to_string(declared) + " frames, the file has " +
                                       std::to_string(s.frames.size()) + " (truncated?)");
  return s;
}

FapStream readFap(const std::filesystem::path& path, const FapLimits& limits) {
  return parseFap(readTextFile(path.string(), limits.maxBytes), path.string(), limits);
}

std::string formatFap(const FapStream& s) {
  std::ostringstream os;
  os << s.version << ' ' << (s.name.empty() ? "facestyler" : s.name) << ' ' << s.fps << ' ' << s.frames.size() << '\n';
  for (const FapFrame& f : s.frames) {
    for (size_t k = 0; k < kFapCount; ++k) os << (f.mask[k] ? '1' : '0') << (k + 1 < kFapCount ? " " : "\n");
    os << f.number;
    for (size_t k = 0; k < kFapCount; ++k) {
      if (!f.mask[k]) continue;
      if (k == 0) os << ' ' << f.viseme.select1 << ' ' << f.viseme.select2 << ' ' << f.viseme.blend << " 0";
      else if (k == 1)
        os << ' ' << f.expression.select1 << ' ' << f.expression.intensity1 << ' ' << f.expression.select2 << ' '
           << f.expression.intensity2 << ' ' << (f.expression.initFace ? 1 : 0) << " 0";
      else os << ' ' << f.value[k];
    }
    os << '\n';
  }
  return os.str();
}

void writeFap(const std::filesystem::path& path, const FapStream& stream) {
  writeFileAtomically(path, formatFap(stream));
}

}  // namespace facestyler
