#include "properties.h"

#include "control/protocol.h"
#include "core/error.h"
#include "fap/fap_file.h"
#include "project/vrml.h"
#include "project/lighting_file.h"
#include "project/semantics_file.h"
#include "image/internal/jpeg_codec.h"
#include "image/internal/orientation.h"
#include "image/png_codec.h"
#include "media/audio_decode.h"
#include "media/video_reader.h"
#include "project/project.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include <array>

namespace facestyler::fuzz {
namespace {

std::string_view textOf(std::span<const std::uint8_t> input) {
  return {reinterpret_cast<const char*>(input.data()), input.size()};
}

[[noreturn]] void broken(const std::string& what, const std::string& detail) {
  throw PropertyBroken(what + "\n" + detail);
}

// Runs `read`; a facestyler::Error must name the file. Returns whether it read.
template <typename Read>
bool readsOrNamesTheFile(Read&& read) {
  try {
    read();
    return true;
  } catch (const Error& e) {
    if (std::string_view(e.what()).find(kFileName) == std::string_view::npos)
      broken("an error without the file name", e.what());
    return false;
  }
}

// format(parse(text)) reads again, and writes the same text again.
template <typename Parse, typename Format>
void writtenTextIsAFixedPoint(Parse&& parse, Format&& format, std::string_view input) {
  std::string first;
  if (!readsOrNamesTheFile([&] { first = format(parse(input)); })) return;
  std::string second;
  try {
    second = format(parse(first));
  } catch (const Error& e) {
    broken("what the writer wrote does not read back", std::string(e.what()) + "\n--- written:\n" + first);
  }
  if (first != second)
    broken("written, read and written again differs", "--- first:\n" + first + "\n--- second:\n" + second);
}

void fap(std::span<const std::uint8_t> input) {
  FapLimits limits;
  limits.maxFrames = 20'000;  // a declared million frames is refused, not allocated, while fuzzing
  writtenTextIsAFixedPoint([&](std::string_view t) { return parseFap(t, kFileName, limits); }, formatFap,
                           textOf(input));
}

void fsp(std::span<const std::uint8_t> input) {
  readsOrNamesTheFile([&] {
    const Project p = parseFsp(textOf(input), kFileName);
    const std::string written = formatFsp(p);
    Project again;
    try {
      again = parseFsp(written, kFileName);
    } catch (const Error& e) {
      broken("a written project does not read back", std::string(e.what()) + "\n--- written:\n" + written);
    }
    if (!(again == p))
      broken("a project written and read back differs", written + "\n--- read back and written:\n" + formatFsp(again));
  });
}

void fdp(std::span<const std::uint8_t> input) {
  writtenTextIsAFixedPoint([](std::string_view t) { return parseFdpFile(t, kFileName); }, formatFdpFile, textOf(input));
}

void vrml(std::span<const std::uint8_t> input) {
  writtenTextIsAFixedPoint([](std::string_view t) { return parseHairVrml(t, kFileName); }, formatHairVrml,
                           textOf(input));
}

void semantics(std::span<const std::uint8_t> input) {
  writtenTextIsAFixedPoint([](std::string_view t) { return parseSemantics(t, kFileName); }, formatSemantics,
                           textOf(input));
}

void lighting(std::span<const std::uint8_t> input) {
  writtenTextIsAFixedPoint([](std::string_view t) { return parseLighting(t, kFileName); }, formatLighting,
                           textOf(input));
}

void checkDecoded(const ImageInfo& info, const Image8& image) {
  if (image.width != info.width || image.height != info.height)
    broken("decoded sides differ from the header's", std::to_string(image.width) + "x" + std::to_string(image.height) +
                                                         " vs " + std::to_string(info.width) + "x" +
                                                         std::to_string(info.height));
  const Image8 upright = applyOrientation(image, info.orientation);
  const bool swaps = swapsSides(info.orientation);
  if (upright.width != (swaps ? image.height : image.width) || upright.height != (swaps ? image.width : image.height))
    broken("the upright copy has the wrong sides", "orientation " + std::to_string(info.orientation));
}

// The header check, and the PNG and JPEG decoders under small limits (so a
// header claiming a huge image is refused before any pixel is decoded).
void image(std::span<const std::uint8_t> input) {
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(input.data()), input.size());
  ImageLimits limits;
  limits.maxSide = 2048;
  limits.maxDecodedBytes = 8u << 20;
  if (hasPngSignature(bytes)) {
    readsOrNamesTheFile([&] {
      const PngHeader header = readPngHeader(kFileName, bytes, limits);
      checkDecoded(header.info, decodePng8(kFileName, bytes, limits));
    });
    readsOrNamesTheFile([&] { decodePngF(kFileName, bytes, limits); });
  } else if (hasJpegSignature(bytes)) {
    readsOrNamesTheFile([&] {
      const JpegHeader header = readJpegHeader(kFileName, bytes, limits);
      if (header.decodable) checkDecoded(header.info, decodeJpeg8(kFileName, bytes, limits));
    });
  } else if (input.size() >= 24) {
    // The limit check itself, on sides and a size taken from the input.
    std::uint64_t v[3] = {};
    for (size_t i = 0; i < 3; ++i)
      for (size_t b = 0; b < 8; ++b) v[i] = (v[i] << 8) | input[i * 8 + b];
    readsOrNamesTheFile([&] { checkImageLimits(kFileName, v[0] >> 40, v[1] >> 40, v[2], limits); });
  }
}

// The audio reader (FFmpeg's demuxers and decoders behind it) on a file of
// these bytes: it decodes at most 30 s into mono at 16 kHz, or throws an
// Error naming the file; nothing else.
void audio(std::span<const std::uint8_t> input) {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("facestyler_fuzz_audio_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  const std::filesystem::path file = dir / kFileName;
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(input.data()), std::streamsize(input.size()));
  }
  constexpr double kSeconds = 30.0;
  readsOrNamesTheFile([&] {
    const MonoAudio sound = decodeAudioFile(file, 16000, kSeconds);
    if (sound.sampleRate != 16000 || sound.samples.empty())
      broken("decoded sound without samples or at another rate", std::to_string(sound.sampleRate));
    if (double(sound.samples.size()) > (kSeconds + 1.0) * 16000.0)
      broken("decoded past the limit", std::to_string(sound.samples.size()) + " samples");
  });
}

// The video reader (FFmpeg's demuxers and decoders behind it, the tracker's
// way in) on a file of these bytes: it hands out at most 40 frames, each of
// the working size it announced, or throws an Error naming the file.
void video(std::span<const std::uint8_t> input) {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("facestyler_fuzz_video_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  const std::filesystem::path file = dir / kFileName;
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(input.data()), std::streamsize(input.size()));
  }
  readsOrNamesTheFile([&] {
    VideoReadOptions o;
    o.maxSide = 64;
    o.maxFrames = 40;
    VideoReader reader(file.string(), o);
    const VideoSourceInfo& info = reader.info();
    if (info.workWidth < 2 || info.workHeight < 2 || std::max(info.workWidth, info.workHeight) > 64)
      broken("a working size outside what was asked",
             std::to_string(info.workWidth) + "x" + std::to_string(info.workHeight));
    VideoFrame f;
    long long n = 0;
    while (reader.next(f)) {
      if (f.image.width != info.workWidth || f.image.height != info.workHeight)
        broken("a frame of another size than announced", std::to_string(f.image.width));
      if (++n > o.maxFrames) broken("more frames than the limit", std::to_string(n));
    }
  });
}

// The control channel's parser on any line: a message or a reason, never an
// exception; the event that answers it is one line of JSON that reads back
// with the same id; a message's id is JSON.
void control(std::span<const std::uint8_t> input) {
  const std::string_view line = textOf(input);
  control::Parsed parsed;
  try {
    parsed = control::parseLine(line);
  } catch (const std::exception& e) {
    broken("the control parser threw", e.what());
  }
  if (parsed.message.has_value() == !parsed.error.empty())
    broken("a line is both a message and an error, or neither", std::string(line.substr(0, 200)));
  const std::string answer =
      parsed.message ? control::event("ok", parsed.message->id) : control::errorEvent(parsed.id, parsed.error);
  if (answer.find('\n') != std::string::npos) broken("an event of more than one line", answer);
  const nlohmann::json back = nlohmann::json::parse(answer, nullptr, false);
  if (back.is_discarded() || !back.is_object() || !back.contains("id"))
    broken("an event that is not a JSON object with an id", answer);
  if (back["id"].dump() != (parsed.message ? parsed.message->id : parsed.id) && !(back["id"].is_null()))
    broken("an event with another id", answer + " vs " + parsed.id);
}

constexpr std::array kProperties{
    Property{"fap", fap},
    Property{"fsp", fsp},
    Property{"fdp", fdp},
    Property{"vrml", vrml},
    Property{"semantics", semantics},
    Property{"lighting", lighting},
    Property{"image", image},
    Property{"audio", audio},
    Property{"video", video},
    Property{"control", control},
};

}  // namespace

std::span<const Property> properties() { return kProperties; }

const Property& property(std::string_view name) {
  for (const Property& p : kProperties)
    if (p.name == name) return p;
  throw std::invalid_argument("no fuzz property named " + std::string(name));
}

}  // namespace facestyler::fuzz
