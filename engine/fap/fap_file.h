// MPEG-4 FAP text streams: a header "version name fps frames", then per frame
// a mask line of 68 flags and a value line (the frame number, then one value
// per set flag; FAP 1 takes 4 values, FAP 2 takes 6). '#' comment lines.
// Tolerant of what is unambiguous (tabs, blank and comment lines, any frame
// numbering, value lines that carry all 68 FAPs, 69-flag masks: FAPs 1-68 and
// one extra flag, always 0), strict about the rest.
#pragma once

#include "fap/fap_table.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace facestyler {

struct Viseme {
  int select1 = 0, select2 = 0, blend = 0;  // blend 0..63: weight of select1 = blend / 63
  bool defined = false;
};

struct Expression {
  int select1 = 0, intensity1 = 0, select2 = 0, intensity2 = 0;  // intensities 0..63
  bool initFace = false, defined = false;
};

struct FapFrame {
  long long number = 0;
  std::array<bool, kFapCount> mask{};
  std::array<int32_t, kFapCount> value{};  // low-level FAPs (3..68), in their units
  Viseme viseme;
  Expression expression;
};

struct FapStream {
  std::string version = "2.1";
  std::string name = "facestyler";
  double fps = 25.0;
  std::vector<FapFrame> frames;
  // What the reader noticed and a user should hear ("file:line: ..."), for the
  // programs to print; never part of the stream (not written, not compared).
  std::vector<std::string> notes;
};

// Limits that keep a hostile file from exhausting memory.
struct FapLimits {
  size_t maxFrames = 10'000'000;
  size_t maxBytes = 512u << 20;
};

FapStream parseFap(std::string_view text, const std::string& fileName, const FapLimits& limits = {});
FapStream readFap(const std::filesystem::path& path, const FapLimits& limits = {});
std::string formatFap(const FapStream& stream);
void writeFap(const std::filesystem::path& path, const FapStream& stream);

}  // namespace facestyler
