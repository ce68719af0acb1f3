// facestyler say: text to a lip-synced talking-head video (H.264 + AAC in MP4),
// and optionally the FAP stream and the sound on their own.
#include "commands.h"
#include "core/error.h"
#include "core/input_file.h"
#include "fap/fap_file.h"
#include "gpu/context.h"
#include "pipeline/playable_head.h"
#include "pipeline/speech_video.h"
#include "progress.h"
#include "scene_args.h"
#include "render/talking_head.h"
#include "speech/recorded_speech.h"
#include "speech/phoneme_visemes.h"
#include "speech/speech_animation.h"
#include "speech/synthesis.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <unistd.h>

namespace facestyler::cli {

namespace {

struct SayArgs {
  std::string text;
  std::string textFile;
  std::string head = "facestyler-demo/head";
  std::string output, fap, wav;
  std::string audio;  // a recording to lip-sync to, instead of the synthetic voice
  std::string voice = "en";
  bool voices = false;  // --voices: list them and stop
  int rate = 175;
  int fps = 25;
  std::string emotion;
  int width = 640, height = 480;
  SceneArgs scene;
};

constexpr size_t kMaxTextBytes = 1u << 20;

std::string readText(const SayArgs& a) {
  if (!a.text.empty() && !a.textFile.empty())
    throw Error(ErrorKind::InvalidInput, "give the text or --text-file, not both");
  if (a.textFile.empty()) return a.text;
  checkInputFile(a.textFile);
  if (std::filesystem::file_size(a.textFile) > kMaxTextBytes)
    throwFileError(ErrorKind::Limit, a.textFile, "longer than 1 MiB of text");
  std::ifstream in(a.textFile, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throwFileError(ErrorKind::Io, a.textFile, "cannot be read");
  return text.str();
}

// An output's folder must exist and be writable: checked before minutes of work.
void checkWritable(const std::string& path) {
  if (path.empty()) return;
  const std::filesystem::path p(path);
  const std::filesystem::path dir = p.parent_path().empty() ? std::filesystem::path(".") : p.parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throwFileError(ErrorKind::Io, path, "its folder does not exist");
  if (std::filesystem::is_directory(p, ec)) throwFileError(ErrorKind::Io, path, "is a folder");
  if (::access(dir.c_str(), W_OK) != 0) throwFileError(ErrorKind::Io, path, "its folder is not writable");
}

// The phonemes the viseme table does not list, as one note ("" when none).
std::string unknownSoundsNote(const Speech& speech, const std::string& voice) {
  std::map<std::string, int> unknown;
  size_t count = 0;
  for (const TimedPhoneme& p : speech.phonemes)
    if (!lookUpViseme(p.ipa).known) unknown[p.ipa]++, ++count;
  std::map<std::string, int> switches;
  for (const TimedPhoneme& p : speech.phonemes)
    if (p.ipa.size() > 2 && p.ipa.front() == '(' && p.ipa.back() == ')') switches[p.ipa]++;
  switches.erase("(" + voice + ")");
  if (!switches.empty()) {
    std::string list;
    for (const auto& [marker, n] : switches) list += (list.empty() ? "" : ", ") + marker;
    printNote("espeak-ng read part of the text in another language " + list +
              " (digits, or a script the voice reads as another language)");
  }
  if (unknown.empty()) return "";
  std::string list;
  for (const auto& [ipa, n] : unknown) list += (list.empty() ? "'" : ", '") + ipa + "' x" + std::to_string(n);
  return std::to_string(count) + " of " + std::to_string(speech.phonemes.size()) +
         " phonemes are not in the viseme table (" + list + "); they take a neutral, half-open mouth";
}

int listVoicesTable() {
  for (const VoiceInfo& v : listVoices())
    std::printf("%-10s %-16s %-8s %s\n", v.engine.c_str(), v.name.c_str(), v.language.c_str(), v.description.c_str());
  return 0;
}

int runSay(const GlobalOptions& global, const SayArgs& a) {
  if (a.voices) return listVoicesTable();
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  if (a.output.empty() && a.fap.empty() && a.wav.empty())
    throw Error(ErrorKind::InvalidInput, "nothing to write: give -o VIDEO, --fap FILE or --wav FILE");
  if (a.width % 2 || a.height % 2)
    throw Error(ErrorKind::InvalidInput, "a video's width and height must be even (" + std::to_string(a.width) + "x" +
                                             std::to_string(a.height) + ")");
  for (const std::string& out : {a.output, a.fap, a.wav}) checkWritable(out);
  if (!a.output.empty()) checkVideoName(a.output);
  if (!a.output.empty()) requireBakedHead(a.head);
  SpeechAnimationOptions animation;
  animation.fps = a.fps;
  if (!a.emotion.empty()) animation.emotion = parseEmotion(a.emotion);
  const std::string text = readText(a);
  std::future<PlayableHead> loading;
  if (!a.output.empty()) loading = loadPlayableHeadAsync(a.head, cacheNote);  // while espeak-ng speaks
  Speech speech;
  if (a.audio.empty()) {
    speech = synthesize(text, SpeechOptions{a.voice, a.rate});
  } else {  // the recording, its phonemes aligned to the text, recognised, or from its loudness
    ProgressBar bar;
    RecordingOptions recording;
    recording.voice = SpeechOptions{a.voice, a.rate};
    recording.align.progress = [&](double f) { bar.update("align", f); };
    recording.recognize = [&](double f) { bar.update("recognise", f); };
    recording.note = [&](const std::string& n) {
      bar.finish();
      printNote(n);
    };
    speech = speechFromRecording(a.audio, text, recording);
  }
  if (const std::string note = unknownSoundsNote(speech, a.voice); !note.empty()) printNote(note);
  const FapStream stream = speechFapStream(visemeTrack(speech), speech.seconds(), animation);
  const double synthesis = std::chrono::duration<double>(Clock::now() - start).count();
  MonoAudio audio{std::move(speech.samples), speech.sampleRate};
  if (!a.fap.empty()) writeFap(a.fap, stream);
  if (!a.wav.empty()) writeWav(a.wav, audio);
  const double seconds = double(audio.samples.size()) / audio.sampleRate;
  if (a.output.empty()) {
    std::printf("%.3f s of speech, %zu FAP frames at %d fps%s%s%s%s\n", seconds, stream.frames.size(), a.fps,
                a.fap.empty() ? "" : " -> ", a.fap.c_str(), a.wav.empty() ? "" : " -> ", a.wav.c_str());
    return 0;
  }

  gpu::Context ctx(contextOptions(global));
  const PlayableHead loaded = loading.get();
  TalkingHead scene(ctx, loaded.build.assets, loaded.rig, VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_D32_SFLOAT, 2);
  applySceneArgs(scene, a.scene, a.head);
  ProgressBar bar;
  SpeechVideoOptions options;
  options.width = a.width;
  options.height = a.height;
  options.progress = [&](double f) { bar.update("render", f); };
  const SpeechVideoTimes t = writeSpeechVideo(ctx, scene, stream, std::move(audio), a.output, options);
  bar.finish();
  const double total = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf(
      "%s: %.3f s of speech, %zu frames %dx%d at %d fps on %s in %.2f s (%.1fx realtime): "
      "synthesis %.2f s, render %.2f s, readback %.2f s, encode %.2f s (its own thread)\n",
      a.output.c_str(), seconds, t.frames, a.width, a.height, a.fps, ctx.device().info().properties.deviceName, total,
      total > 0 ? seconds / total : 0.0, synthesis, t.renderSeconds, t.readbackSeconds, t.encodeSeconds);
  return validationExit(ctx);
}

}  // namespace

Command addSayCommand(CLI::App& app, const GlobalOptions& global) {
  auto a = std::make_shared<SayArgs>();
  CLI::App* sub =
      app.add_subcommand("say", "Text to a lip-synced talking-head video (H.264 + AAC), FAP stream and WAV");
  sub->add_option("text", a->text, "What the head says (UTF-8)");
  sub->add_option("--text-file", a->textFile, "Read the text from this file");
  sub->add_option("-o,--output", a->output, "Video file (.mp4, .mov or .mkv)");
  sub->add_option("--audio", a->audio,
                  "Lip-sync to this recording (WAV, MP3, Ogg, FLAC, ...) of the text, instead of the synthetic voice");
  sub->add_option("--fap", a->fap, "Also write the FAP stream here");
  sub->add_option("--wav", a->wav, "Also write the sound here (16-bit PCM WAV)");
  sub->add_option("--head", a->head, "Baked head directory (facestyler bake)")->capture_default_str();
  sub->add_option("--voice", a->voice, "espeak-ng voice or language, or flite:slt|rms|awb|kal16 (see --voices)")
      ->capture_default_str();
  sub->add_flag("--voices", a->voices, "List every voice of every engine and stop");
  sub->add_option("--rate", a->rate, "Speaking rate, words per minute")
      ->check(CLI::Range(80, 450))
      ->capture_default_str();
  sub->add_option("--fps", a->fps, "Frames per second of the stream and the video")
      ->check(CLI::Range(1, 120))
      ->capture_default_str();
  sub->add_option("--emotion", a->emotion,
                  "An expression while speaking: joy|sadness|anger|fear|disgust|surprise[:0..1]");
  sub->add_option("--width", a->width, "Video width (even)")->check(CLI::Range(16, 4096))->capture_default_str();
  sub->add_option("--height", a->height, "Video height (even)")->check(CLI::Range(16, 4096))->capture_default_str();
  addSceneOptions(sub, a->scene);
  sub->footer(
      "Examples:\n  facestyler say \"Hello there.\" --head me/head -o hello.mp4\n  facestyler say --text-file talk.txt "
      "--audio talk.wav --head me/head -o talk.mp4 --fap talk.fap");
  return {sub, [&global, a] { return runSay(global, *a); }};
}

}  // namespace facestyler::cli
