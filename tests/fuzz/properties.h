// What each reader must do with any input, checked by the libFuzzer targets
// (fuzz_main.cpp, built by tools/fuzz.sh) and, on every seed and every input
// the fuzzer ever found, by the ordinary test suite (test_fuzz_regressions.cpp):
//   1. it returns, or throws facestyler::Error whose message names the file;
//      any other exception, a crash, a leak, a hang or a sanitizer report is a bug;
//   2. what it accepts, written by the matching writer, reads back to the same
//      thing (or, where the writer rounds, the written text is a fixed point);
//   3. images: a decoded image has the sides its header announced.
// A broken property throws PropertyBroken (to libFuzzer: a crash).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace facestyler::fuzz {

inline constexpr const char* kFileName = "fuzz-input";

struct PropertyBroken : std::logic_error {
  using std::logic_error::logic_error;
};

struct Property {
  std::string_view name;  // also the corpus folder: tests/fuzz/corpus/<name>/
  void (*check)(std::span<const std::uint8_t> input);
};

// fap, fsp, fdp, vrml, semantics, lighting, image, audio, video, control.
std::span<const Property> properties();
const Property& property(std::string_view name);  // throws std::invalid_argument for an unknown name

}  // namespace facestyler::fuzz
