#include "bench/bench_say.h"

#include "bench/spawn.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "gpu/context.h"
#include "pipeline/playable_head.h"
#include "pipeline/speech_video.h"
#include "project/text_reader.h"
#include "render/talking_head.h"
#include "speech/speech_animation.h"
#include "speech/synthesis.h"
#include "core/statistics.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace facestyler::bench {

namespace {

// About ten seconds at espeak-ng's default rate.
constexpr const char* kSentence =
    "Good morning. This talking head was made from a single photograph, and it speaks any sentence you type, "
    "with its lips in time with the sound, at twice the speed of real time. Thank you for listening.";

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

std::vector<SayCell> runSayBench(gpu::Context& ctx, const GenericHead& generic, const std::filesystem::path& head,
                                 const std::vector<Resolution>& sizes, int runs, const std::filesystem::path& output) {
  std::filesystem::create_directories(output);
  const PlayableHead loaded = loadPlayableHead(generic, head);
  TalkingHead scene(ctx, loaded.build.assets, loaded.rig, VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_D32_SFLOAT, 2);
  std::vector<SayCell> cells;
  for (const Resolution& r : sizes) {
    std::vector<double> synthesis, render, readback, encode, total;
    SayCell cell;
    cell.resolution = r;
    for (int i = 0; i < runs; ++i) {
      const auto start = std::chrono::steady_clock::now();
      Speech speech = synthesize(kSentence);
      const FapStream stream = speechFapStream(visemeTrack(speech), speech.seconds(), {});
      synthesis.push_back(seconds(start));
      cell.speechSeconds = speech.seconds();
      SpeechVideoOptions options;
      options.width = int(r.width);
      options.height = int(r.height);
      const auto video = output / ("say_" + std::to_string(r.width) + "x" + std::to_string(r.height) + ".mp4");
      const SpeechVideoTimes t =
          writeSpeechVideo(ctx, scene, stream, MonoAudio{std::move(speech.samples), speech.sampleRate}, video, options);
      total.push_back(seconds(start));
      render.push_back(t.renderSeconds);
      readback.push_back(t.readbackSeconds);
      encode.push_back(t.encodeSeconds);
    }
    cell.synthesisS = median(synthesis);
    cell.renderS = median(render);
    cell.readbackS = median(readback);
    cell.encodeS = median(encode);
    cell.totalS = median(total);
    cells.push_back(cell);
  }
  return cells;
}

FirstAudio runFirstAudioBench(const std::filesystem::path& head, int runs, const std::filesystem::path& output) {
  std::filesystem::create_directories(output);
  const std::filesystem::path report = output / "say_viewer.json";
  // SDL's disk driver where there is no sound card: a real device clock, the sound written to a file.
  const bool noCard = !std::filesystem::exists("/dev/snd") && !std::getenv("SDL_AUDIODRIVER");
  if (noCard) {
    ::setenv("SDL_AUDIODRIVER", "disk", 1);
    ::setenv("SDL_DISKAUDIOFILE", (output / "say_viewer_audio.raw").c_str(), 1);
  }
  FirstAudio out;
  const char* display = std::getenv("DISPLAY");
  for (int i = 0; i < runs; ++i) {
    std::vector<std::string> args;
    if (!display || !*display) args = {"xvfb-run", "-a"};
    args.insert(args.end(),
                {viewerPath("bench --say").string(), "--head", head.string(), "--say", "Hello.", "--quit-after-speech",
                 "--width", "640", "--height", "480", "--report-json", report.string()});
    std::fflush(stdout);
    if (const int rc = runProgram(args, "bench --say"); rc != 0)
      throw Error(ErrorKind::Io, "bench --say: the viewer exited with " + std::to_string(rc));
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(readTextFile(report.string()));
      out.driver = j.at("audio_driver").get<std::string>();
      out.firstAudioS.push_back(j.at("first_audio_s").get<double>());
      out.afterFirstFrameS.push_back(j.at("first_audio_after_first_frame_s").get<double>());
      out.firstFrameS.push_back(j.at("first_frame_s").get<double>());
    } catch (const nlohmann::json::exception& e) {
      throwFileError(ErrorKind::Format, report.string(), std::string("not the viewer's report: ") + e.what());
    }
  }
  if (noCard) {
    ::unsetenv("SDL_AUDIODRIVER");
    ::unsetenv("SDL_DISKAUDIOFILE");
  }
  return out;
}

void writeSayReports(const std::vector<SayCell>& cells, const FirstAudio& audio, const std::string& device,
                     const std::filesystem::path& output) {
  std::string csv = "width,height,speech_s,synthesis_s,render_s,readback_s,encode_s,total_s,realtime\n";
  nlohmann::json j = {{"device", device}, {"cells", nlohmann::json::array()}};
  for (const SayCell& c : cells) {
    char line[256];
    std::snprintf(line, sizeof line, "%u,%u,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.2f\n", c.resolution.width,
                  c.resolution.height, c.speechSeconds, c.synthesisS, c.renderS, c.readbackS, c.encodeS, c.totalS,
                  c.realtime());
    csv += line;
    j["cells"].push_back({{"width", c.resolution.width},
                          {"height", c.resolution.height},
                          {"speech_s", c.speechSeconds},
                          {"synthesis_s", c.synthesisS},
                          {"render_s", c.renderS},
                          {"readback_s", c.readbackS},
                          {"encode_s", c.encodeS},
                          {"total_s", c.totalS},
                          {"realtime", c.realtime()}});
  }
  j["viewer"] = {{"audio_driver", audio.driver},
                 {"first_frame_s", audio.firstFrameS},
                 {"first_audio_s", audio.firstAudioS},
                 {"first_audio_after_first_frame_s", audio.afterFirstFrameS}};
  writeFileAtomically(output / "say.csv", csv);
  writeFileAtomically(output / "say.json", j.dump(2) + "\n");
}

std::string sayTable(const std::vector<SayCell>& cells, const FirstAudio& audio) {
  std::string s =
      "| video | speech | synthesis | render | readback | encode (overlapped) | total | realtime |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const SayCell& c : cells) {
    char line[256];
    std::snprintf(line, sizeof line, "| %ux%u | %.2f s | %.2f s | %.2f s | %.2f s | %.2f s | %.2f s | %.1fx |\n",
                  c.resolution.width, c.resolution.height, c.speechSeconds, c.synthesisS, c.renderS, c.readbackS,
                  c.encodeS, c.totalS, c.realtime());
    s += line;
  }
  if (!audio.firstAudioS.empty()) {
    s += "\nviewer --say (" + audio.driver + "): first audio";
    for (size_t i = 0; i < audio.firstAudioS.size(); ++i) {
      char cell[96];
      std::snprintf(cell, sizeof cell, "%s %.3f s after start (%.3f s after the first frame)", i ? "," : "",
                    audio.firstAudioS[i], audio.afterFirstFrameS[i]);
      s += cell;
    }
    s += "; the first run is the cold start\n";
  }
  return s;
}

}  // namespace facestyler::bench
