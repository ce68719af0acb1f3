// facestyler web: a self-contained folder that shows the baked head (or the
// full-body avatar) in the browser and says a line with our own audio and
// visemes: index.html, player.js (three.js, our player), avatar.glb (the ARKit
// and Oculus shapes), line.wav, line.json (the visemes, blinks and head
// motion, frame by frame) and the JavaScript it imports, vendored from npm at
// build time and embedded in this program. Written as one output set
// (core/output_set.h): a failed run leaves the folder as it was.
#include "commands.h"
#include "core/error.h"
#include "core/atomic_file.h"
#include "core/output_set.h"
#include "export_head.h"
#include "media/video_writer.h"
#include "pipeline/playable_head.h"
#include "speech/speech_animation.h"
#include "speech/synthesis.h"
#include "facestyler_web_assets.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

namespace facestyler::cli {
namespace {

// The longest line a page says: a few sentences (espeak-ng's audio and the
// track grow with it; a page is not a reader for a book).
constexpr size_t kMaxPageText = 1000;

struct WebArgs {
  std::string head = "facestyler-demo/head";
  std::string output;
  std::string say;
  std::string textFile;
  std::string voice = "en";
  int rate = 175;
  uint32_t textureSize = 1024;
  bool headOnly = false;
  const CLI::Option* sayOption = nullptr;  // given, even as ""
};

std::string lineText(const WebArgs& a) {
  if (!a.say.empty() && !a.textFile.empty())
    throw Error(ErrorKind::InvalidInput, "give --say or --text-file, not both");
  std::string text = a.say;
  if (a.sayOption && a.sayOption->count() && text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw Error(ErrorKind::InvalidInput, "the line to say (--say) is empty");
  if (!a.textFile.empty()) {
    std::ifstream in(a.textFile, std::ios::binary);
    if (!in) throwFileError(ErrorKind::Io, a.textFile, "cannot be read");
    std::ostringstream s;
    s << in.rdbuf();
    text = s.str();
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
      throwFileError(ErrorKind::InvalidInput, a.textFile, "is empty");
  }
  if (text.size() > kMaxPageText)
    throw Error(ErrorKind::Limit, "the line is " + std::to_string(text.size()) + " bytes; a page says at most " +
                                      std::to_string(kMaxPageText));
  return text;
}

// The Oculus viseme names the track drives (viseme_sil, then MPEG-4's 1..14), then the blinks.
const std::vector<std::string>& trackNames() {
  static const std::vector<std::string> names = {"viseme_sil",   "viseme_PP",    "viseme_FF", "viseme_TH", "viseme_DD",
                                                 "viseme_kk",    "viseme_CH",    "viseme_SS", "viseme_nn", "viseme_RR",
                                                 "viseme_aa",    "viseme_E",     "viseme_I",  "viseme_O",  "viseme_U",
                                                 "eyeBlinkLeft", "eyeBlinkRight"};
  return names;
}

// The line's track: each frame's viseme weights (FAP 1's two visemes and
// their blend), blinks (FAPs 19, 20) and head turn (FAPs 48-50, radians).
nlohmann::json lineTrack(const Speech& speech, const FapStream& stream) {
  nlohmann::json doc;
  doc["fps"] = stream.fps;
  doc["seconds"] = speech.seconds();
  doc["text"] = speech.text;
  doc["names"] = trackNames();
  doc["frames"] = nlohmann::json::array();
  doc["head"] = nlohmann::json::array();
  FapValues state{};
  auto round4 = [](double v) { return std::round(v * 1e4) / 1e4; };
  for (const FapFrame& f : stream.frames) {
    const FapValues values = expandFrame(f, state);
    std::vector<double> w(trackNames().size(), 0.0);
    if (f.viseme.defined) {
      const double a = double(f.viseme.blend) / 63.0;
      w[size_t(std::clamp(f.viseme.select1, 0, 14))] += a;
      w[size_t(std::clamp(f.viseme.select2, 0, 14))] += 1.0 - a;
    } else {
      w[0] = 1.0;
    }
    w[15] = std::clamp(double(values[18]) / 1024.0, 0.0, 1.0);
    w[16] = std::clamp(double(values[19]) / 1024.0, 0.0, 1.0);
    for (double& x : w) x = round4(x);
    doc["frames"].push_back(w);
    const double au = 1e-5;
    doc["head"].push_back({round4(values[47] * au), round4(values[48] * au), round4(values[49] * au)});
  }
  doc["words"] = nlohmann::json::array();
  for (size_t i = 0; i < speech.wordStarts.size(); ++i) {
    nlohmann::json word = {{"start", round4(double(speech.wordStarts[i]) / speech.sampleRate)}};
    if (i < speech.wordOffsets.size() && speech.wordOffsets[i] >= 0) word["at"] = speech.wordOffsets[i];
    doc["words"].push_back(word);
  }
  return doc;
}

int runWeb(const WebArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  requireBakedHead(a.head);
  if (web::embeddedFiles().size() < 3)
    throw Error(
        ErrorKind::InvalidInput,
        "this build has no web page's JavaScript (three.js, TalkingHead): run tools/setup.sh --web, which installs "
        "them from npm, and build again");
  const std::string text = lineText(a);
  {
    const std::filesystem::path out(a.output);
    std::error_code ec;
    const std::filesystem::path parent = out.parent_path().empty() ? "." : out.parent_path();
    if (!std::filesystem::is_directory(parent, ec))
      throwFileError(ErrorKind::Io, a.output, "its folder does not exist");
    if (std::filesystem::exists(out, ec) && !std::filesystem::is_directory(out, ec))
      throwFileError(ErrorKind::Io, a.output, "is a file, not a folder");
  }
  Speech speech;
  FapStream stream;
  if (!text.empty()) {
    speech = synthesize(text, SpeechOptions{a.voice, a.rate});
    stream = speechFapStream(visemeTrack(speech), speech.seconds(), SpeechAnimationOptions{});
  }
  OutputSetOptions set;
  set.prefix = "web";
  set.note = printNote;
  set.knownNames = {"index.html", "player.js", "avatar.glb", "line.json", "line.wav", "vendor"};
  GltfExportReport glb;
  publishOutputSet(a.output, set, [&](const std::filesystem::path& dir) {
    std::vector<std::string> names;
    for (const web::EmbeddedFile& f : web::embeddedFiles()) {
      const std::filesystem::path to = dir / std::string(f.name);
      std::filesystem::create_directories(to.parent_path());
      writeBytesAtomically(to, f.bytes);
      const std::string top = std::string(f.name.substr(0, f.name.find('/')));
      if (std::find(names.begin(), names.end(), top) == names.end()) names.push_back(top);
    }
    HeadExport request;
    request.head = a.head;
    request.output = (dir / "avatar.glb").string();
    request.morphSet = MorphSet::Arkit;
    request.body = !a.headOnly;
    request.textureSize = a.textureSize;
    glb = exportBakedHead(request);
    names.push_back("avatar.glb");
    writeFileAtomically(dir / "line.json", lineTrack(speech, stream).dump() + "\n");
    names.push_back("line.json");
    if (!text.empty()) {
      writeWav(dir / "line.wav", MonoAudio{speech.samples, speech.sampleRate});
      names.push_back("line.wav");
    }
    return names;
  });
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "%s: index.html, avatar.glb (%.1f MB, %zu joints)%s in %.2f s; serve the folder (python3 -m http.server) "
      "and open it\n",
      a.output.c_str(), double(glb.bytes) / 1e6, glb.joints,
      text.empty() ? "" : (", a " + std::to_string(int(std::lround(speech.seconds()))) + " s line").c_str(), s);
  return 0;
}

}  // namespace

Command addWebCommand(CLI::App& app, const GlobalOptions&) {
  auto a = std::make_shared<WebArgs>();
  CLI::App* sub = app.add_subcommand(
      "web", "Write a web page (a folder) where the avatar says a line with our audio and visemes, in three.js");
  sub->add_option("head", a->head, "Baked head directory (facestyler bake)")->capture_default_str();
  sub->add_option("-o,--output", a->output, "The page's folder")->required();
  a->sayOption = sub->add_option("--say", a->say, "The line the avatar says (at most 1000 bytes)");
  sub->add_option("--text-file", a->textFile, "The line, from a UTF-8 text file");
  sub->add_option("--voice", a->voice, "espeak-ng voice or language, or flite:NAME (facestyler say --voices)")
      ->capture_default_str();
  sub->add_option("--rate", a->rate, "Words per minute")->check(CLI::Range(80, 450))->capture_default_str();
  sub->add_option("--texture-size", a->textureSize, "The maps' largest side in the page's GLB (0 = as baked)")
      ->check(CLI::Range(0u, 16384u))
      ->capture_default_str();
  sub->add_flag("--head-only", a->headOnly, "The head and its bust, not the full-body avatar");
  sub->footer(
      "Examples:\n  facestyler web me/head -o page/ --say \"Hello, I am a talking head.\"\n  python3 -m http.server -d "
      "page");
  return {sub, [a] { return runWeb(*a); }};
}

}  // namespace facestyler::cli
