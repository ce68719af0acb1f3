// `facestyler bench --say` (and `--align` alone): forced alignment measured on
// voices the features were not made from. Each voice (three of Flite's,
// espeak-ng at other rates and pitches) speaks lines whose phoneme and word
// times it reports; the recording goes through a WAV file and the decoder, is
// aligned against the transcript's espeak-ng synthesis, and each onset is
// compared with the truth. Also: the share of 10 ms frames whose viseme class
// matches the truth's; without the transcript, the words heard right and
// their onsets; a minute from its file with and without the transcript, timed;
// and a 10-minute recording's drift, time and memory. align.json / align.csv.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace facestyler::bench {

struct AlignmentRow {
  std::string voice;  // the recording's voice, "engine voice @ rate"
  int lines = 0;
  std::vector<double> wordErrorsS;      // |aligned - true| word onsets
  std::vector<double> phonemeErrorsS;   // phoneme onsets, where both engines name the same phonemes
  double visemeMatch = 0;               // share of frames with the true viseme class
  double minDiagonal = 1, maxCost = 0;  // the least confident line's (AlignmentQuality)
  int lowConfidence = 0;                // lines the check would call low confidence
  // Without the transcript: the words recognised (PocketSphinx), then aligned.
  // Each change of viseme class in the truth, to the nearest change to the
  // same class in the result (at most 0.5 s).
  std::vector<double> shapeErrorsS, recognisedShapeErrorsS;
  double recognisedMatch = 0;  // share of frames with the true viseme class
  double recogniseSeconds = 0, soundSeconds = 0;
  // The words heard right (the longest common subsequence of the spoken and
  // the heard words), and their onset errors.
  size_t spokenWords = 0, heardWords = 0;
  std::vector<double> heardWordErrorsS;
};

// A minute of sound from its file: seconds per 60 s, all of it (decoding,
// recognition, synthesis, matching).
struct SpeedRow {
  std::string voice;
  double seconds = 0, withText = 0, without = 0;
};

struct AlignmentReport {
  std::vector<AlignmentRow> rows;
  double longSeconds = 0;  // the long recording's length
  double driftS = 0;       // the least-squares slope of the onset error over it, times its length
  double longMedianS = 0, longP90S = 0;
  double alignPer60S = 0;  // seconds to align 60 s of sound (decoded, features, matching)
  double longPeakRssMb = 0, peakRssBeforeMb = 0, longTableMb = 0;
  size_t progressReports = 0;
  std::vector<SpeedRow> speed;
};

AlignmentReport runAlignmentBench(const std::filesystem::path& output);
std::string alignmentTable(const AlignmentReport& report);

}  // namespace facestyler::bench
