#include "fap/fap_file.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/quote.h"
#include "project/text_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <span>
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
  size_t linesLeftAtMost() const {
    return pos_ >= text_.size() ? 0 : size_t(std::count(text_.begin() + std::ptrdiff_t(pos_), text_.end(), '\n')) + 1;
  }

private:
  std::string_view text_;
  const std::string& file_;
  size_t pos_ = 0;
  int number_ = 0;
  bool done_ = false;
};

// The header is 'version name fps frames', its name any number of words: a long
// name (a sentence, a file path with spaces) reads; past 4096 fields the line
// is refused as no header, so memory stays bounded by the line.
constexpr size_t kMaxHeaderFields = 4096;
constexpr size_t kMaxFrameFields = 80;  // a value line: frame number + 4 + 6 + 66 = 77

bool toNumber(std::string_view t, double& out) {
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  return ec == std::errc() && ptr == t.data() + t.size() && std::isfinite(out);
}

// How many values FAP 1 and FAP 2 take on one value line. The standard: 4
// (select1 select2 blend def) and 6 (select1 intensity1 select2 intensity2
// init def). Other systems write fewer: FAP 1 as 3 (no def) or 1 (select1
// alone), FAP 2 as 5 (no def), 4 (no init, def) or 2 (the first expression
// alone). A line is read the one way its count allows; a count that two
// readings fit (both FAPs shortened) is refused as ambiguous.
struct ValueCounts {
  size_t viseme = 4, expression = 6;
  bool allFaps = false;  // the line carries all 68 FAPs (standard widths), the mask says which count
};

// The value counts a line of `found` numbers fits, or why it fits none.
struct CountsFit {
  ValueCounts counts;
  std::string error;  // empty: it fits
};

CountsFit fitValueCounts(bool viseme, bool expression, size_t lowLevel, size_t found) {
  const size_t full = 1 + 4 + 6 + (kFapCount - 2);
  if (found == full && (!viseme || !expression || lowLevel != kFapCount - 2)) return {{4, 6, true}, {}};
  static constexpr size_t kVisemeWidths[] = {4, 3, 1};
  static constexpr size_t kExpressionWidths[] = {6, 5, 4, 2};
  std::vector<ValueCounts> fits;
  for (size_t a : viseme ? std::span<const size_t>(kVisemeWidths) : std::span<const size_t>(kVisemeWidths).first(1))
    for (size_t b :
         expression ? std::span<const size_t>(kExpressionWidths) : std::span<const size_t>(kExpressionWidths).first(1))
      if (1 + (viseme ? a : 0) + (expression ? b : 0) + lowLevel == found) fits.push_back({a, b, false});
  const size_t standard = 1 + (viseme ? 4 : 0) + (expression ? 6 : 0) + lowLevel;
  if (fits.empty())
    return {{},
            "expected " + std::to_string(standard) + " numbers (frame number and the masked FAPs), found " +
                std::to_string(found)};
  // The standard reading, when it fits, is the reading.
  for (const ValueCounts& c : fits)
    if (c.viseme == 4 && c.expression == 6) return {c, {}};
  if (fits.size() > 1)
    return {{},
            std::to_string(found) + " numbers with FAP 1 and FAP 2 both shortened read two ways (e.g. FAP 1 with " +
                std::to_string(fits[0].viseme) + " values and FAP 2 with " + std::to_string(fits[0].expression) +
                ", or " + std::to_string(fits[1].viseme) + " and " + std::to_string(fits[1].expression) +
                "): ambiguous; write them in full (4 and 6)"};
  return {fits[0], {}};
}

// The FAPs a mask sets beyond FAP 1 and FAP 2 (each takes one value).
size_t lowLevelCount(std::span<const bool> flags) { return size_t(std::count(flags.begin() + 2, flags.end(), true)); }

}  // namespace

FapStream parseFap(std::string_view text, const std::string& fileName, const FapLimits& limits) {
  auto fail = [&](int line, const std::string& what) -> void {
    throw Error(ErrorKind::Format, fileName + ":" + std::to_string(line) + ": " + what);
  };
  if (text.size() > limits.maxBytes) throwFileError(ErrorKind::Limit, fileName, "FAP file is too large");
  LineCursor cursor(text, fileName);
  Line h;
  if (!cursor.next(h, kMaxHeaderFields))
    throw Error(ErrorKind::Format, fileName + ":" + std::to_string(cursor.lastLine()) +
                                       ": the file ends before its header (empty FAP file)");

  FapStream s;
  if (h.tokens.size() < 4) fail(h.number, "header must be 'version name fps frames'");
  double fps = 0, frames = 0;
  if (!toNumber(h.tokens[h.tokens.size() - 2], fps) || fps <= 0.0 || fps > 1000.0)
    fail(h.number, "frame rate '" + std::string(h.tokens[h.tokens.size() - 2]) + "' must be a number in (0, 1000]");
  if (!toNumber(h.tokens.back(), frames) || frames < 0 || frames != std::floor(frames))
    fail(h.number, "frame count '" + std::string(h.tokens.back()) + "' must be a whole number");
  if (frames > double(limits.maxFrames))
    fail(h.number,
         "frame count " + std::string(h.tokens.back()) + " exceeds the limit of " + std::to_string(limits.maxFrames));
  s.version = std::string(h.tokens[0]);
  s.name.clear();
  for (size_t i = 1; i + 2 < h.tokens.size(); ++i) s.name += (s.name.empty() ? "" : " ") + std::string(h.tokens[i]);
  s.fps = fps;
  const auto declared = size_t(frames);
  s.frames.reserve(std::min<size_t>(declared, (cursor.linesLeftAtMost() + 1) / 2));

  Line maskLine, valueLine;
  size_t maskWidth = 0;  // the first mask line's: 68, or 69 (FAPs 1-68, then one extra flag)
  bool toldOfTheOtherReading =
      false;  // the note on a 69-flag line that a leading FAP 0 slot would also fit: once a file
  std::array<bool, kFapCount + 1> flags{};
  while (cursor.next(maskLine, kMaxFrameFields)) {
    if (s.frames.size() >= declared)
      fail(maskLine.number, "more frames than the " + std::to_string(declared) + " the header declares");
    FapFrame f;
    const size_t width = maskLine.tokens.size();
    if (width != kFapCount && width != kFapCount + 1)
      fail(maskLine.number,
           "mask line must have 68 flags (or 69: FAPs 1-68, then one extra flag), found " + std::to_string(width));
    if (maskWidth == 0) maskWidth = width;
    if (width != maskWidth)
      fail(maskLine.number, "mask line has " + std::to_string(width) + " flags, the first mask line " +
                                std::to_string(maskWidth) + " (a file uses one width)");
    for (size_t k = 0; k < width; ++k) {
      const std::string_view t = maskLine.tokens[k];
      if (t != "0" && t != "1")
        fail(maskLine.number,
             (k < kFapCount ? "mask flag " + std::to_string(k + 1) : std::string("the extra (69th) mask flag")) +
                 " is '" + std::string(t) + "', not 0 or 1");
      flags[k] = t == "1";
    }
    if (width == kFapCount + 1 && flags[kFapCount])
      fail(maskLine.number, "a 69-flag mask line's last flag (the extra one after FAPs 1-68) must be 0, found '1'");
    std::copy_n(flags.begin(), kFapCount, f.mask.begin());
    const size_t lowLevel = lowLevelCount(f.mask);
    if (!cursor.next(valueLine, kMaxFrameFields))
      fail(maskLine.number, "file ends after a mask line (truncated: no values)");
    std::vector<double> v;
    v.reserve(valueLine.tokens.size());
    for (std::string_view t : valueLine.tokens) {
      double x = 0;
      if (!toNumber(t, x)) fail(valueLine.number, quoteInput(t) + " is not a number");
      if (std::abs(x) > 2147483647.0) fail(valueLine.number, "value " + std::string(t) + " is out of range");
      v.push_back(x);
    }
    const CountsFit fit = fitValueCounts(f.mask[0], f.mask[1], lowLevel, v.size());
    // The other reading of 69 flags, an unused FAP 0 slot first: no producer is
    // known to write it, so it is never taken; where it would fit, the error or
    // a note says so (a file that reads two ways is never read silently).
    bool otherFits = false;
    if (width == kFapCount + 1 && !flags[0]) {
      const std::span<const bool> shifted(flags.begin() + 1, kFapCount);
      otherFits = !std::equal(shifted.begin(), shifted.end(), f.mask.begin()) &&
                  fitValueCounts(shifted[0], shifted[1], lowLevelCount(shifted), v.size()).error.empty();
    }
    if (!fit.error.empty())
      fail(valueLine.number,
           fit.error + (otherFits ? " (read with an unused FAP 0 slot before FAPs 1-68, the mask would fit; "
                                    "69-flag masks are read as FAPs 1-68, then one extra flag)"
                                  : ""));
    if (otherFits && !toldOfTheOtherReading) {
      toldOfTheOtherReading = true;
      s.notes.push_back(fileName + ":" + std::to_string(maskLine.number) +
                        ": a 69-flag mask line read as FAPs 1-68, then one extra flag; read with an unused FAP 0 slot "
                        "first it would fit too (said once a file)");
    }
    const ValueCounts counts = fit.counts;
    if (v[0] != std::floor(v[0])) fail(valueLine.number, "frame number must be a whole number");
    f.number = static_cast<long long>(v[0]);
    size_t at = 1;
    for (size_t k = 0; k < kFapCount; ++k) {
      const bool take = f.mask[k];
      const size_t n = k == 0 ? counts.viseme : k == 1 ? counts.expression : 1;
      if (!take && !counts.allFaps) continue;
      if (take) {
        auto iv = [&](size_t j) { return j < n ? int(std::lround(v[at + j])) : 0; };
        if (k == 0) {
          // select1 alone: that viseme, whole (blend 63 gives select1 all the weight).
          f.viseme = {iv(0), iv(1), n == 1 ? 63 : iv(2), true};
          if (f.viseme.select1 < 0 || f.viseme.select1 > 14 || f.viseme.select2 < 0 || f.viseme.select2 > 14)
            fail(valueLine.number, "viseme select must be 0..14");
          if (f.viseme.blend < 0 || f.viseme.blend > 63) fail(valueLine.number, "viseme blend must be 0..63");
        } else if (k == 1) {
          f.expression = {iv(0), iv(1), iv(2), iv(3), iv(4) != 0, true};
          if (f.expression.select1 < 0 || f.expression.select1 > 6 || f.expression.select2 < 0 ||
              f.expression.select2 > 6)
            fail(valueLine.number, "expression select must be 0..6");
          if (f.expression.intensity1 < 0 || f.expression.intensity1 > 63 || f.expression.intensity2 < 0 ||
              f.expression.intensity2 > 63)
            fail(valueLine.number, "expression intensity must be 0..63");
        } else {
          f.value[k] = int32_t(std::lround(v[at]));
        }
      }
      at += n;
    }
    s.frames.push_back(f);
  }
  if (s.frames.size() != declared)
    throw Error(ErrorKind::Format, fileName + ":" + std::to_string(cursor.lastLine()) +
                                       ": the file ends here; the header (line " + std::to_string(h.number) +
                                       ") declares " + std::to_string(declared) + " frames, the file has " +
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
      else
        os << ' ' << f.value[k];
    }
    os << '\n';
  }
  return os.str();
}

void writeFap(const std::filesystem::path& path, const FapStream& stream) {
  writeFileAtomically(path, formatFap(stream));
}

}  // namespace facestyler
