#include "bench/bench_align.h"

#include "core/atomic_file.h"
#include "core/statistics.h"
#include "media/audio_decode.h"
#include "media/video_writer.h"
#include "speech/forced_alignment.h"
#include "speech/phoneme_visemes.h"
#include "speech/recorded_speech.h"
#include "speech/speech_animation.h"
#include "speech/synthesis.h"

#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>

namespace facestyler::bench {

namespace {

constexpr const char* kLines[] = {
    "The museum opens at nine and closes at five in the evening.",
    "Every lesson in this course has its own narrator and its own pictures.",
    "Turn left at the second door, then take the stairs up to the top floor.",
    "She bought fresh bread, warm milk and a bowl of ripe plums.",
    "Please move the blue boxes over by the window before we leave.",
    "When the wind blows from the west, the boats stay safely in the harbour.",
};

struct Voice {
  const char* name;
  int rate;
};
constexpr Voice kVoices[] = {{"flite:slt", 175}, {"flite:rms", 175}, {"flite:awb", 175},
                             {"en+f3", 135},     {"en+m3", 220},     {"en-us", 175}};

// The recording as a user gives it: written to `wav` and decoded at the transcript's rate.
Speech recorded(const Speech& voice, int rate, const std::filesystem::path& wav) {
  writeWav(wav, MonoAudio{voice.samples, voice.sampleRate});
  Speech out;
  out.samples = decodeAudioFile(wav, rate).samples;
  out.sampleRate = rate;
  const double scale = double(rate) / voice.sampleRate;
  for (const TimedPhoneme& p : voice.phonemes) out.phonemes.push_back({p.ipa, std::llround(double(p.sample) * scale)});
  for (int64_t w : voice.wordStarts) out.wordStarts.push_back(std::llround(double(w) * scale));
  out.wordOffsets = voice.wordOffsets;
  out.text = voice.text;
  return out;
}

// Each word both engines report, paired by where it begins in the text (the
// engines split a line into words differently: "second door," may be two
// events or three), but for the first, which espeak-ng puts at 0, in the
// leading silence.
void wordErrors(const Speech& truth, const Speech& found, std::vector<double>& out) {
  const auto starts = [](const Speech& s) {
    std::map<int, int64_t> at;
    for (size_t w = 0; w < s.wordStarts.size() && w < s.wordOffsets.size(); ++w)
      if (s.wordOffsets[w] >= 0) at.emplace(s.wordOffsets[w], s.wordStarts[w]);
    return at;
  };
  const std::map<int, int64_t> t = starts(truth), f = starts(found);
  for (auto it = t.begin(); it != t.end(); ++it)
    if (const auto m = f.find(it->first); it != t.begin() && m != f.end())
      out.push_back(std::abs(double(m->second - it->second)) / truth.sampleRate);
}

// The words of two different texts (what was said, what was heard) paired
// by their longest common subsequence: the onset error of each word heard
// right.
void heardWordErrors(const Speech& truth, const Speech& heard, std::vector<double>& out, size_t& words, size_t& right) {
  struct Word {
    std::string name;
    int64_t start;
  };
  const auto wordsOf = [](const Speech& s) {
    std::vector<Word> list;
    for (size_t w = 0; w < s.wordStarts.size() && w < s.wordOffsets.size(); ++w) {
      if (s.wordOffsets[w] < 0 || (!list.empty() && s.wordOffsets[w] == s.wordOffsets[w - 1])) continue;
      std::string name;
      for (size_t c = size_t(s.wordOffsets[w]);
           c < s.text.size() && std::isalpha(static_cast<unsigned char>(s.text[c])); ++c)
        name += char(std::tolower(static_cast<unsigned char>(s.text[c])));
      if (!name.empty()) list.push_back({name, s.wordStarts[w]});
    }
    return list;
  };
  const std::vector<Word> t = wordsOf(truth), h = wordsOf(heard);
  std::vector<std::vector<int>> lcs(t.size() + 1, std::vector<int>(h.size() + 1, 0));
  for (size_t i = t.size(); i-- > 0;)
    for (size_t j = h.size(); j-- > 0;)
      lcs[i][j] = t[i].name == h[j].name ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
  words += t.size() - 1;
  for (size_t i = 0, j = 0; i < t.size() && j < h.size();) {
    if (t[i].name == h[j].name) {
      if (i > 0) {  // the first word: at 0 for espeak-ng, in the silence
        out.push_back(std::abs(double(h[j].start - t[i].start)) / truth.sampleRate);
        ++right;
      }
      ++i, ++j;
    } else if (lcs[i + 1][j] >= lcs[i][j + 1]) {
      ++i;
    } else {
      ++j;
    }
  }
}

// The viseme classes: lips closed, lips to teeth, rounded, open, the rest (tongue, teeth, rest).
int classOf(int viseme) {
  if (viseme == 1 || viseme == 2) return viseme;
  if (viseme == 13 || viseme == 14) return 13;
  if (viseme == 10 || viseme == 11 || viseme == 12) return 10;
  return viseme == 0 ? 0 : 3;
}

// Each change to a viseme class in `truth`, to the nearest change to that class in `found`.
void shapeErrors(const std::vector<VisemeKey>& truth, const std::vector<VisemeKey>& found, std::vector<double>& out) {
  int previous = -1;
  for (const VisemeKey& k : truth) {
    const int c = classOf(k.viseme);
    if (c == previous) continue;
    previous = c;
    double best = 0.5;
    int foundPrevious = -1;
    for (const VisemeKey& f : found) {
      const int fc = classOf(f.viseme);
      if (fc != foundPrevious && fc == c) best = std::min(best, std::abs(f.seconds - k.seconds));
      foundPrevious = fc;
    }
    out.push_back(best);
  }
}

}  // namespace

AlignmentReport runAlignmentBench(const std::filesystem::path& output) {
  std::filesystem::create_directories(output);
  const std::filesystem::path wav = output / "align_recording.wav";
  AlignmentReport report;
  for (const Voice& v : kVoices) {
    AlignmentRow row;
    row.voice = std::string(v.name) + " @ " + std::to_string(v.rate);
    size_t frames = 0, matching = 0, recognisedMatching = 0;
    for (const char* line : kLines) {
      const Speech transcript = synthesize(line);
      const Speech truth = recorded(synthesize(line, {v.name, v.rate}), transcript.sampleRate, wav);
      AlignmentQuality quality;
      const Speech aligned = alignToRecording(transcript, truth.samples, {}, &quality);
      ++row.lines;
      row.minDiagonal = std::min(row.minDiagonal, quality.diagonal);
      row.maxCost = std::max(row.maxCost, quality.meanCost);
      row.lowConfidence += quality.confident ? 0 : 1;
      const double rate = truth.sampleRate;
      wordErrors(truth, aligned, row.wordErrorsS);
      if (aligned.phonemes.size() == truth.phonemes.size())
        for (size_t p = 0; p < truth.phonemes.size(); ++p)
          if (!truth.phonemes[p].ipa.empty() && truth.phonemes[p].ipa == aligned.phonemes[p].ipa)
            row.phonemeErrorsS.push_back(std::abs(double(aligned.phonemes[p].sample - truth.phonemes[p].sample)) /
                                         rate);
      const std::vector<VisemeKey> a = visemeTrack(aligned), t = visemeTrack(truth);
      for (double s = 0.0; s < truth.seconds(); s += 0.01, ++frames)
        matching += classOf(visemeAt(a, s)) == classOf(visemeAt(t, s));
      shapeErrors(t, a, row.shapeErrorsS);
      // Without the transcript: the same file.
      const auto start = std::chrono::steady_clock::now();
      const Speech heard = speechFromRecording(wav, "", RecordingOptions{});
      row.recogniseSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      row.soundSeconds += truth.seconds();
      const std::vector<VisemeKey> h = visemeTrack(heard);
      for (double s = 0.0; s < truth.seconds(); s += 0.01)
        recognisedMatching += classOf(visemeAt(h, s)) == classOf(visemeAt(t, s));
      shapeErrors(t, h, row.recognisedShapeErrorsS);
      heardWordErrors(truth, heard, row.heardWordErrorsS, row.spokenWords, row.heardWords);
    }
    row.visemeMatch = frames ? double(matching) / double(frames) : 0.0;
    row.recognisedMatch = frames ? double(recognisedMatching) / double(frames) : 0.0;
    report.rows.push_back(std::move(row));
    std::printf("  aligned %s\n", report.rows.back().voice.c_str());
    std::fflush(stdout);
  }

  // A minute of sound, from its file, with and without the transcript (all
  // of speechFromRecording: decoding, recognition, synthesis, matching).
  for (const char* voice : {"flite:rms", "en-us"}) {
    std::string text;
    while (text.size() < 900)
      for (const char* line : kLines) text += std::string(line) + " ";
    const Speech minute = synthesize(text, {voice, 175});
    writeWav(wav, MonoAudio{minute.samples, minute.sampleRate});
    SpeedRow speed;
    speed.voice = std::string(voice) + " @ 175";
    speed.seconds = minute.seconds();
    for (const bool withText : {true, false}) {
      const auto start = std::chrono::steady_clock::now();
      speechFromRecording(wav, withText ? text : "", RecordingOptions{});
      (withText ? speed.withText : speed.without) =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / speed.seconds * 60.0;
    }
    report.speed.push_back(speed);
  }

  // Ten minutes in one piece, from its file: drift, time and memory.
  std::string text;
  while (text.size() < 9000)
    for (const char* line : kLines) text += std::string(line) + " ";
  const Speech truth = recorded(synthesize(text, {"en+f3", 150}), 22050, wav);
  rusage before{};
  getrusage(RUSAGE_SELF, &before);
  RecordingOptions options;
  AlignmentQuality quality;
  options.quality = &quality;
  size_t reports = 0;
  options.align.progress = [&](double) { ++reports; };
  const auto start = std::chrono::steady_clock::now();
  const Speech aligned = speechFromRecording(wav, text, options);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  rusage after{};
  getrusage(RUSAGE_SELF, &after);
  std::error_code ec;
  std::filesystem::remove(wav, ec);
  report.longSeconds = truth.seconds();
  report.alignPer60S = took / (report.longSeconds / 60.0);
  report.longPeakRssMb = double(after.ru_maxrss) / 1024.0;
  report.peakRssBeforeMb = double(before.ru_maxrss) / 1024.0;
  report.progressReports = reports;
  report.longTableMb = double(quality.tableBytes) / 1e6;
  std::vector<double> at, error, absolute;
  {
    std::map<int, int64_t> found;
    for (size_t w = 0; w < aligned.wordStarts.size(); ++w) found.emplace(aligned.wordOffsets[w], aligned.wordStarts[w]);
    for (size_t w = 1; w < truth.wordStarts.size(); ++w)
      if (const auto m = found.find(truth.wordOffsets[w]); m != found.end() && truth.wordOffsets[w] > 0) {
        at.push_back(double(truth.wordStarts[w]) / truth.sampleRate);
        error.push_back(double(m->second - truth.wordStarts[w]) / truth.sampleRate);
        absolute.push_back(std::abs(error.back()));
      }
  }
  if (at.size() > 2) {
    const double mx = std::accumulate(at.begin(), at.end(), 0.0) / double(at.size());
    const double my = std::accumulate(error.begin(), error.end(), 0.0) / double(error.size());
    double sxy = 0, sxx = 0;
    for (size_t i = 0; i < at.size(); ++i) sxy += (at[i] - mx) * (error[i] - my), sxx += (at[i] - mx) * (at[i] - mx);
    report.driftS = sxx > 0 ? sxy / sxx * report.longSeconds : 0.0;
  }
  report.longMedianS = percentile(absolute, 0.5);
  report.longP90S = percentile(absolute, 0.9);

  nlohmann::json j = {{"transcript_voice", "en @ 175"}, {"voices", nlohmann::json::array()}};
  std::string csv = "voice,lines,word_median_s,word_p90_s,phoneme_median_s,phoneme_p90_s,viseme_class_match\n";
  for (const AlignmentRow& r : report.rows) {
    j["voices"].push_back({{"voice", r.voice},
                           {"lines", r.lines},
                           {"words", r.wordErrorsS.size()},
                           {"word_median_s", percentile(r.wordErrorsS, 0.5)},
                           {"word_p90_s", percentile(r.wordErrorsS, 0.9)},
                           {"phonemes", r.phonemeErrorsS.size()},
                           {"phoneme_median_s", percentile(r.phonemeErrorsS, 0.5)},
                           {"phoneme_p90_s", percentile(r.phonemeErrorsS, 0.9)},
                           {"viseme_class_match", r.visemeMatch},
                           {"min_diagonal", r.minDiagonal},
                           {"max_mean_cost", r.maxCost},
                           {"low_confidence_lines", r.lowConfidence},
                           {"shape_change_median_s", percentile(r.shapeErrorsS, 0.5)},
                           {"shape_change_p90_s", percentile(r.shapeErrorsS, 0.9)},
                           {"no_transcript",
                            {{"shape_change_median_s", percentile(r.recognisedShapeErrorsS, 0.5)},
                             {"shape_change_p90_s", percentile(r.recognisedShapeErrorsS, 0.9)},
                             {"viseme_class_match", r.recognisedMatch},
                             {"words_spoken", r.spokenWords},
                             {"words_heard_right", r.heardWords},
                             {"word_median_s", percentile(r.heardWordErrorsS, 0.5)},
                             {"word_p90_s", percentile(r.heardWordErrorsS, 0.9)},
                             {"seconds_per_60s", r.soundSeconds > 0 ? r.recogniseSeconds / r.soundSeconds * 60 : 0}}}});
    char line[256];
    std::snprintf(line, sizeof line, "%s,%d,%.4f,%.4f,%.4f,%.4f,%.3f\n", r.voice.c_str(), r.lines,
                  percentile(r.wordErrorsS, 0.5), percentile(r.wordErrorsS, 0.9), percentile(r.phonemeErrorsS, 0.5),
                  percentile(r.phonemeErrorsS, 0.9), r.visemeMatch);
    csv += line;
  }
  j["long"] = {{"seconds", report.longSeconds},
               {"drift_s", report.driftS},
               {"word_median_s", report.longMedianS},
               {"word_p90_s", report.longP90S},
               {"align_s_per_60s", report.alignPer60S},
               {"peak_rss_mb", report.longPeakRssMb},
               {"peak_rss_before_mb", report.peakRssBeforeMb},
               {"step_table_mb", report.longTableMb},
               {"progress_reports", report.progressReports}};
  j["minute"] = nlohmann::json::array();
  for (const SpeedRow& r : report.speed)
    j["minute"].push_back({{"voice", r.voice},
                           {"seconds", r.seconds},
                           {"with_transcript_s_per_60s", r.withText},
                           {"without_transcript_s_per_60s", r.without}});
  writeFileAtomically(output / "align.json", j.dump(2) + "\n");
  writeFileAtomically(output / "align.csv", csv);
  return report;
}

std::string alignmentTable(const AlignmentReport& report) {
  std::string s =
      "| recording's voice | word onset median | p90 | phoneme onset median | p90 | viseme class match | "
      "confidence: least diagonal, most distant line |\n"
      "|---|---|---|---|---|---|---|\n";
  const auto ms = [](double seconds) { return std::to_string(int(std::lround(seconds * 1000))) + " ms"; };
  for (const AlignmentRow& r : report.rows) {
    const bool phonemes = !r.phonemeErrorsS.empty();
    char match[96];
    std::snprintf(match, sizeof match, "%.0f%% | %.0f%%, %.1f", r.visemeMatch * 100, r.minDiagonal * 100, r.maxCost);
    s += "| " + r.voice + " | " + ms(percentile(r.wordErrorsS, 0.5)) + " | " + ms(percentile(r.wordErrorsS, 0.9)) +
         " | " + (phonemes ? ms(percentile(r.phonemeErrorsS, 0.5)) : "(other phone set)") + " | " +
         (phonemes ? ms(percentile(r.phonemeErrorsS, 0.9)) : "") + " | " + match +
         (r.lowConfidence ? " (" + std::to_string(r.lowConfidence) + " called low)" : "") + " |\n";
  }
  s += "\n| recording's voice | words heard right | their onsets: median | p90 | shape changes: median | p90 | "
       "(with the transcript: median | p90) | viseme class match |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const AlignmentRow& r : report.rows) {
    char line[192];
    std::snprintf(line, sizeof line, "| %s | %zu of %zu (%.0f%%) | ", r.voice.c_str(), r.heardWords, r.spokenWords,
                  r.spokenWords ? 100.0 * double(r.heardWords) / double(r.spokenWords) : 0.0);
    char match[32];
    std::snprintf(match, sizeof match, " | %.0f%% |\n", r.recognisedMatch * 100);
    s += line + ms(percentile(r.heardWordErrorsS, 0.5)) + " | " + ms(percentile(r.heardWordErrorsS, 0.9)) + " | " +
         ms(percentile(r.recognisedShapeErrorsS, 0.5)) + " | " + ms(percentile(r.recognisedShapeErrorsS, 0.9)) +
         " | (" + ms(percentile(r.shapeErrorsS, 0.5)) + " | " + ms(percentile(r.shapeErrorsS, 0.9)) + ")" + match;
  }
  s += "\n| a minute of sound, from its file | seconds with the transcript | without |\n|---|---|---|\n";
  for (const SpeedRow& r : report.speed) {
    char line[160];
    std::snprintf(line, sizeof line, "| %s, %.0f s | %.1f | %.1f |\n", r.voice.c_str(), r.seconds, r.withText,
                  r.without);
    s += line;
  }
  char tail[256];
  std::snprintf(
      tail, sizeof tail,
      "\n%.0f s from its file, in one piece: word onsets %.0f ms median, %.0f ms p90, drift %.0f ms; %.2f s a minute; "
      "step table %.1f MB, the process's peak memory %.0f MB before it, %.0f MB after; %zu progress reports\n",
      report.longSeconds, report.longMedianS * 1000, report.longP90S * 1000,
      std::abs(report.driftS) < 5e-4 ? 0.0 : report.driftS * 1000, report.alignPer60S, report.longTableMb,
      report.peakRssBeforeMb, report.longPeakRssMb, report.progressReports);
  s += tail;
  return s;
}

}  // namespace facestyler::bench
