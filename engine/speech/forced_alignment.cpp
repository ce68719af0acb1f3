#include "speech/forced_alignment.h"

#include "core/error.h"
#include "speech/internal/speech_features.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace facestyler {

namespace {

// A match is confident when at least this share of its steps are diagonal
// (both sounds advancing together): the same words in another voice keep
// ~0.7, a different sentence wanders in runs of one sound against many (~0.4).
constexpr double kConfidentDiagonal = 0.55;
// ... and its frames are closer than this on average (the normalised features
// of unrelated sounds, noise, lie about sqrt(2 x 26) = 7.2 apart).
constexpr double kConfidentCost = 6.45;
// The coarsest level is matched whole when both sounds have at most this many
// frames there (or the shorter has too few to halve again).
constexpr int64_t kWholeFrames = 1500;
constexpr int64_t kFewestFrames = 64;
// How far (frames of each level) the match may leave the coarser level's path.
constexpr int64_t kRadius = 24;
// Frames (10 ms) of the recording one frame of the synthesis may stand for
// before it is taken for a pause.
constexpr int64_t kLongestHold = 30;

int hopOf(int sampleRate) { return std::max(1, sampleRate / 100); }

// Each pair of frames averaged: half as many.
SpeechFeatures halved(const SpeechFeatures& f) {
  SpeechFeatures out;
  out.frames = (f.frames + 1) / 2;
  out.values.resize(size_t(out.frames * SpeechFeatures::kDims));
  for (int64_t i = 0; i < out.frames; ++i) {
    const float* x = f.row(2 * i);
    const float* y = f.row(std::min(2 * i + 1, f.frames - 1));
    float* o = out.values.data() + i * SpeechFeatures::kDims;
    for (int d = 0; d < SpeechFeatures::kDims; ++d) o[d] = 0.5f * (x[d] + y[d]);
  }
  return out;
}

// For each row, the columns the match may use: [lo, hi], both never falling.
struct Corridor {
  std::vector<int64_t> lo, hi;
};

struct Cell {
  int64_t i, j;
};

struct Path {
  std::vector<Cell> cells;  // from (0, 0) to (rows - 1, columns - 1)
  double cost = 0.0;        // the sum of the frame distances along it
  int64_t diagonals = 0;    // steps where both sounds advance
  size_t tableBytes = 0;    // the step table it needed
};

Corridor whole(int64_t rows, int64_t columns) {
  return {std::vector<int64_t>(size_t(rows), 0), std::vector<int64_t>(size_t(rows), columns - 1)};
}

// The finer level's corridor: every cell of the coarser path covers 2 x 2
// finer ones, widened by kRadius rows and columns on each side.
Corridor around(const Path& coarse, int64_t rows, int64_t columns) {
  Corridor c{std::vector<int64_t>(size_t(rows), columns), std::vector<int64_t>(size_t(rows), -1)};
  for (const Cell& p : coarse.cells)
    for (int64_t i = 2 * p.i; i <= std::min(2 * p.i + 1, rows - 1); ++i) {
      c.lo[size_t(i)] = std::min(c.lo[size_t(i)], 2 * p.j);
      c.hi[size_t(i)] = std::max(c.hi[size_t(i)], std::min(2 * p.j + 1, columns - 1));
    }
  Corridor out = c;
  for (int64_t i = 0; i < rows; ++i) {  // lo and hi never fall along the rows: the window's ends are its extremes
    out.lo[size_t(i)] = std::max<int64_t>(0, c.lo[size_t(std::max<int64_t>(0, i - kRadius))] - kRadius);
    out.hi[size_t(i)] = std::min(columns - 1, c.hi[size_t(std::min(rows - 1, i + kRadius))] + kRadius);
  }
  out.lo[0] = 0;
  out.hi[size_t(rows - 1)] = columns - 1;
  return out;
}

struct Progress {
  const AlignmentOptions& options;
  int64_t total = 1, done = 0;
  void rows(int64_t n) {
    done += n;
    if (options.progress) options.progress(std::min(1.0, double(done) / double(total)));
  }
};

// The cheapest monotone match of rows a to columns b inside the corridor.
Path warp(const SpeechFeatures& a, const SpeechFeatures& b, const Corridor& corridor, Progress& progress) {
  const int64_t n = a.frames;
  std::vector<size_t> offset(size_t(n) + 1, 0);
  for (int64_t i = 0; i < n; ++i)
    offset[size_t(i) + 1] = offset[size_t(i)] + size_t(corridor.hi[size_t(i)] - corridor.lo[size_t(i)] + 1);
  std::vector<uint8_t> step(offset[size_t(n)], 0);  // 0 diagonal, 1 from i-1, 2 from j-1
  constexpr float kInf = std::numeric_limits<float>::infinity();
  std::vector<float> previous, current;
  for (int64_t i = 0; i < n; ++i) {
    const int64_t lo = corridor.lo[size_t(i)], hi = corridor.hi[size_t(i)];
    const int64_t plo = i > 0 ? corridor.lo[size_t(i - 1)] : 0, phi = i > 0 ? corridor.hi[size_t(i - 1)] : -1;
    current.assign(size_t(hi - lo + 1), kInf);
    const float* x = a.row(i);
    for (int64_t j = lo; j <= hi; ++j) {
      const float* y = b.row(j);
      float cost = 0.0f;
      for (int d = 0; d < SpeechFeatures::kDims; ++d) cost += (x[d] - y[d]) * (x[d] - y[d]);
      cost = std::sqrt(cost);
      if (i == 0 && j == 0) {
        current[0] = cost;
        continue;
      }
      const auto above = [&](int64_t jj) { return jj >= plo && jj <= phi ? previous[size_t(jj - plo)] : kInf; };
      float best = above(j - 1);
      uint8_t from = 0;
      if (const float d = above(j); d < best) best = d, from = 1;
      if (j > lo && current[size_t(j - 1 - lo)] < best) best = current[size_t(j - 1 - lo)], from = 2;
      if (best == kInf) continue;
      current[size_t(j - lo)] = best + cost;
      step[offset[size_t(i)] + size_t(j - lo)] = from;
    }
    std::swap(previous, current);
    if (i % 500 == 499 || i == n - 1) progress.rows(i % 500 + 1);
  }
  const int64_t m = b.frames;
  if (corridor.hi[size_t(n - 1)] != m - 1 || previous.back() == kInf)
    throw Error(ErrorKind::InvalidInput, "the recording and its transcript cannot be aligned");
  Path out;
  out.cost = previous.back();
  out.tableBytes = step.size();
  int64_t i = n - 1, j = m - 1;
  for (;;) {
    out.cells.push_back({i, j});
    if (i == 0 && j == 0) break;
    const uint8_t from = step[offset[size_t(i)] + size_t(j - corridor.lo[size_t(i)])];
    out.diagonals += from == 0;
    if (from == 0) --i, --j;
    else if (from == 1)
      --i;
    else
      --j;
  }
  std::reverse(out.cells.begin(), out.cells.end());
  return out;
}

// Coarse to fine, as FastDTW (Salvador and Chan, 2007): both sounds halved
// until the coarsest level is small enough to match whole, then each finer
// level matched in a corridor around the coarser one's path. Time and memory
// grow with the frames times the corridor's width, not with their product.
Path matchSounds(const SpeechFeatures& a, const SpeechFeatures& b, const AlignmentOptions& options) {
  std::vector<SpeechFeatures> rows, columns;  // the levels below the finest, finest first
  const SpeechFeatures* x = &a;
  const SpeechFeatures* y = &b;
  Progress progress{options};
  progress.total = a.frames;
  rows.reserve(24);
  columns.reserve(24);
  while (std::max(x->frames, y->frames) > kWholeFrames && std::min(x->frames, y->frames) >= 2 * kFewestFrames) {
    rows.push_back(halved(*x));
    columns.push_back(halved(*y));
    x = &rows.back();
    y = &columns.back();
    progress.total += x->frames;
  }
  Path path = warp(*x, *y, whole(x->frames, y->frames), progress);
  size_t table = path.tableBytes;
  for (size_t level = rows.size(); level-- > 0;) {
    const SpeechFeatures& r = level == 0 ? a : rows[level - 1];
    const SpeechFeatures& c = level == 0 ? b : columns[level - 1];
    path = warp(r, c, around(path, r.frames, c.frames), progress);
    table = std::max(table, path.tableBytes);
  }
  path.tableBytes = table;
  return path;
}

}  // namespace

Speech alignToRecording(const Speech& synthetic, std::vector<int16_t> recording, const AlignmentOptions& options,
                        AlignmentQuality* quality) {
  if (recording.empty()) throw Error(ErrorKind::InvalidInput, "the recording holds no sound");
  const int rate = synthetic.sampleRate;
  const int hop = hopOf(rate);
  const SpeechFeatures a = speechFeatures(recording, rate);          // the recording: rows i
  const SpeechFeatures b = speechFeatures(synthetic.samples, rate);  // the synthesis: columns j
  const int64_t m = b.frames;
  const Path found = matchSounds(a, b, options);
  if (quality) {
    const double steps = double(found.cells.size());
    quality->meanCost = found.cost / steps;
    quality->diagonal = double(found.diagonals) / steps;
    quality->confident = quality->diagonal >= kConfidentDiagonal && quality->meanCost <= kConfidentCost;
    quality->tableBytes = found.tableBytes;
  }
  // For each column, the rows matched to it. A phoneme starts at its first
  // column's first row, unless the recording holds that one frame for longer
  // than anyone holds a sound: then the frame is silence (the start of a
  // word espeak-ng reports a frame early) held through the speaker's pause,
  // and the phoneme starts where the pause ends.
  std::vector<int64_t> firstRow(size_t(m), -1), lastRow(size_t(m), 0);
  for (const Cell& c : found.cells) {
    if (firstRow[size_t(c.j)] < 0) firstRow[size_t(c.j)] = c.i;
    lastRow[size_t(c.j)] = c.i;
  }
  const auto place = [&](int64_t sample) {
    const size_t frame = size_t(std::clamp<int64_t>(sample / hop, 0, m - 1));
    const int64_t row = lastRow[frame] - firstRow[frame] > kLongestHold ? lastRow[frame] : firstRow[frame];
    return std::min<int64_t>(row * hop, int64_t(recording.size()));
  };

  Speech out;
  out.sampleRate = rate;
  for (const TimedPhoneme& p : synthetic.phonemes) out.phonemes.push_back({p.ipa, place(p.sample)});
  for (int64_t s : synthetic.wordStarts) out.wordStarts.push_back(place(s));
  out.wordOffsets = synthetic.wordOffsets;
  out.text = synthetic.text;
  for (size_t k = 1; k < out.phonemes.size(); ++k)  // monotone, as the path
    out.phonemes[k].sample = std::max(out.phonemes[k].sample, out.phonemes[k - 1].sample);
  out.samples = std::move(recording);
  return out;
}

}  // namespace facestyler
