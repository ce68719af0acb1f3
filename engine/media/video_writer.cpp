#include "media/video_writer.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "media/internal/av_error.h"
#include "media/internal/av_handles.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswresample/swresample.h>
#include <libswscale/swscale.h>
}

#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

namespace facestyler {

namespace {

struct FormatDeleter {
  void operator()(AVFormatContext* f) const {
    if (f && f->pb && !(f->oformat->flags & AVFMT_NOFILE)) avio_closep(&f->pb);
    avformat_free_context(f);
  }
};
struct SwsDeleter {
  void operator()(SwsContext* s) const { sws_freeContext(s); }
};
struct SwrDeleter {
  void operator()(SwrContext* s) const { swr_free(&s); }
};
using FormatPtr = std::unique_ptr<AVFormatContext, FormatDeleter>;
using media::CodecPtr;
using media::FramePtr;
using media::PacketPtr;

constexpr int kMaxAudioFrame = 4096;

FramePtr allocFrame() {
  FramePtr f(av_frame_alloc());
  if (!f) throw Error(ErrorKind::Limit, "out of memory for a video frame");
  return f;
}

// One encoder feeding one stream of the container.
struct Track {
  CodecPtr codec;
  AVStream* stream = nullptr;
};

void drain(AVFormatContext* format, Track& track, const std::filesystem::path& path) {
  PacketPtr packet(av_packet_alloc());
  for (;;) {
    const int r = avcodec_receive_packet(track.codec.get(), packet.get());
    if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
    media::checkAv(r, path, "encoding failed");
    av_packet_rescale_ts(packet.get(), track.codec->time_base, track.stream->time_base);
    packet->stream_index = track.stream->index;
    media::checkAv(av_interleaved_write_frame(format, packet.get()), path, "writing failed");
  }
}

void encode(AVFormatContext* format, Track& track, const AVFrame* frame, const std::filesystem::path& path) {
  media::checkAv(avcodec_send_frame(track.codec.get(), frame), path, "encoding failed");
  drain(format, track, path);
}

}  // namespace

struct VideoWriter::State {
  std::filesystem::path path;
  VideoSettings settings;
  MonoAudio audio;
  FormatPtr format;
  Track video, sound;
  std::unique_ptr<SwsContext, SwsDeleter> scale;
  std::unique_ptr<SwrContext, SwrDeleter> resample;
  FramePtr yuv, pcm;
  int64_t framesEncoded = 0;
  int64_t samplesEncoded = 0;
  int64_t audioBase = 0;  // live: the sample audio.samples[0] is (those encoded are let go)
  bool headerWritten = false;
  bool draining = false;  // finish(): the worker is done, the last sound may be a short frame

  std::mutex mutex;
  std::condition_variable changed;
  std::deque<std::pair<Image8, std::vector<int16_t>>> queue;
  bool closing = false;
  std::exception_ptr failure;
  VideoTimes times;
  std::thread worker;

  void openVideo();
  void openAudio();
  void encodeFrame(const Image8& rgba);
  void encodeAudioUntil(int64_t sample);
  void run();
};

void VideoWriter::State::openVideo() {
  const bool raw = settings.container == "nut";
  const AVCodec* codec = raw ? avcodec_find_encoder(AV_CODEC_ID_RAWVIDEO) : avcodec_find_encoder_by_name("libx264");
  if (!codec && !raw) codec = avcodec_find_encoder(AV_CODEC_ID_H264);
  if (!codec)
    throwFileError(
        ErrorKind::MissingFeature, path.string(),
        raw ? "FFmpeg has no raw video encoder" : "FFmpeg has no H.264 encoder (install libavcodec59 with libx264)");
  video.codec.reset(avcodec_alloc_context3(codec));
  AVCodecContext* c = video.codec.get();
  c->width = settings.width;
  c->height = settings.height;
  c->time_base = {1, settings.fps};
  c->framerate = {settings.fps, 1};
  c->pix_fmt = AV_PIX_FMT_YUV420P;
  c->gop_size = settings.live ? settings.fps : 2 * settings.fps;
  // The frames are sRGB converted with BT.601 coefficients in limited range (swscale's default).
  c->color_range = AVCOL_RANGE_MPEG;
  c->colorspace = AVCOL_SPC_SMPTE170M;
  c->color_primaries = AVCOL_PRI_BT709;
  c->color_trc = AVCOL_TRC_IEC61966_2_1;
  if (format->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* options = nullptr;
  if (std::strcmp(codec->name, "libx264") == 0) {
    av_dict_set(&options, "preset", settings.preset, 0);
    av_dict_set_int(&options, "crf", settings.crf, 0);
    if (settings.live) av_dict_set(&options, "tune", "zerolatency", 0);
  }
  const int r = avcodec_open2(c, codec, &options);
  av_dict_free(&options);
  media::checkAv(r, path, "cannot open the H.264 encoder");
  video.stream = avformat_new_stream(format.get(), nullptr);
  if (!video.stream) throwFileError(ErrorKind::Limit, path.string(), "cannot add a video stream");
  video.stream->time_base = c->time_base;
  video.stream->avg_frame_rate = c->framerate;
  media::checkAv(avcodec_parameters_from_context(video.stream->codecpar, c), path, "video parameters");
  scale.reset(sws_getContext(settings.width, settings.height, AV_PIX_FMT_RGBA, settings.width, settings.height,
                             AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr));
  if (!scale) throwFileError(ErrorKind::InvalidInput, path.string(), "cannot convert RGBA frames to YUV 4:2:0");
  yuv = allocFrame();
  yuv->format = c->pix_fmt;
  yuv->width = c->width;
  yuv->height = c->height;
  media::checkAv(av_frame_get_buffer(yuv.get(), 0), path, "video frame");
}

void VideoWriter::State::openAudio() {
  const bool raw = settings.container == "nut";
  const AVCodec* codec = avcodec_find_encoder(raw ? AV_CODEC_ID_PCM_S16LE : AV_CODEC_ID_AAC);
  if (!codec)
    throwFileError(ErrorKind::MissingFeature, path.string(),
                   raw ? "FFmpeg has no PCM encoder" : "FFmpeg has no AAC encoder");
  sound.codec.reset(avcodec_alloc_context3(codec));
  AVCodecContext* c = sound.codec.get();
  c->sample_fmt = raw ? AV_SAMPLE_FMT_S16 : AV_SAMPLE_FMT_FLTP;
  c->sample_rate = audio.sampleRate;
  if (!raw) c->bit_rate = 96000;
  av_channel_layout_default(&c->ch_layout, 1);
  c->time_base = {1, audio.sampleRate};
  if (format->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  media::checkAv(avcodec_open2(c, codec, nullptr), path, "cannot open the AAC encoder");
  sound.stream = avformat_new_stream(format.get(), nullptr);
  if (!sound.stream) throwFileError(ErrorKind::Limit, path.string(), "cannot add an audio stream");
  sound.stream->time_base = c->time_base;
  media::checkAv(avcodec_parameters_from_context(sound.stream->codecpar, c), path, "audio parameters");
  SwrContext* swr = nullptr;
  media::checkAv(swr_alloc_set_opts2(&swr, &c->ch_layout, c->sample_fmt, c->sample_rate, &c->ch_layout,
                                     AV_SAMPLE_FMT_S16, audio.sampleRate, 0, nullptr),
                 path, "audio conversion");
  resample.reset(swr);
  media::checkAv(swr_init(swr), path, "audio conversion");
  pcm = allocFrame();
  pcm->format = c->sample_fmt;
  pcm->sample_rate = c->sample_rate;
  pcm->nb_samples = c->frame_size > 0 ? c->frame_size : 1024;
  if (pcm->nb_samples > kMaxAudioFrame)
    throwFileError(ErrorKind::MissingFeature, path.string(), "the AAC encoder's frames are too long");
  media::checkAv(av_channel_layout_copy(&pcm->ch_layout, &c->ch_layout), path, "audio layout");
  media::checkAv(av_frame_get_buffer(pcm.get(), 0), path, "audio frame");
}

void VideoWriter::State::encodeFrame(const Image8& rgba) {
  if (rgba.width != settings.width || rgba.height != settings.height)
    throwFileError(ErrorKind::InvalidInput, path.string(),
                   "frame of " + std::to_string(rgba.width) + "x" + std::to_string(rgba.height) + " in a video of " +
                       std::to_string(settings.width) + "x" + std::to_string(settings.height));
  media::checkAv(av_frame_make_writable(yuv.get()), path, "video frame");
  const uint8_t* source[1] = {rgba.pixels.data()};
  const int stride[1] = {rgba.width * 4};
  sws_scale(scale.get(), source, stride, 0, rgba.height, yuv->data, yuv->linesize);
  yuv->pts = framesEncoded++;
  encode(format.get(), video, yuv.get(), path);
}

void VideoWriter::State::encodeAudioUntil(int64_t until) {
  if (!sound.codec) return;
  const int64_t end = audioBase + int64_t(audio.samples.size());
  until = std::min<int64_t>(until, end);
  const int n = pcm->nb_samples;
  // Live, only whole frames until the end (more sound comes); else the last one short or padded.
  while (samplesEncoded < until && (!settings.live || end - samplesEncoded >= n || draining)) {
    media::checkAv(av_frame_make_writable(pcm.get()), path, "audio frame");
    const int64_t count = std::min<int64_t>(n, end - samplesEncoded);
    // The last frame is short where the encoder allows it, else padded with silence.
    const bool shortLast = count < n && (sound.codec->codec->capabilities &
                                         (AV_CODEC_CAP_SMALL_LAST_FRAME | AV_CODEC_CAP_VARIABLE_FRAME_SIZE));
    pcm->nb_samples = shortLast ? int(count) : n;
    int16_t block[kMaxAudioFrame] = {};
    std::memcpy(block, audio.samples.data() + (samplesEncoded - audioBase), size_t(count) * sizeof(int16_t));
    const uint8_t* in[1] = {reinterpret_cast<const uint8_t*>(block)};
    media::checkAv(swr_convert(resample.get(), pcm->data, pcm->nb_samples, in, pcm->nb_samples), path,
                   "audio conversion");
    pcm->pts = samplesEncoded;
    samplesEncoded += count;
    encode(format.get(), sound, pcm.get(), path);
    pcm->nb_samples = n;
  }
  if (settings.live && samplesEncoded > audioBase) {
    audio.samples.erase(audio.samples.begin(), audio.samples.begin() + (samplesEncoded - audioBase));
    audioBase = samplesEncoded;
  }
}

void VideoWriter::State::run() {
  try {
    for (;;) {
      Image8 frame;
      std::vector<int16_t> heard;
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return closing || !queue.empty(); });
        if (queue.empty()) return;
        frame = std::move(queue.front().first);
        heard = std::move(queue.front().second);
        queue.pop_front();
      }
      audio.samples.insert(audio.samples.end(), heard.begin(), heard.end());
      changed.notify_all();
      const auto start = std::chrono::steady_clock::now();
      encodeFrame(frame);
      encodeAudioUntil((framesEncoded * int64_t(audio.sampleRate)) / settings.fps);
      const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::lock_guard lock(mutex);
      times.encodeSeconds += spent;
    }
  } catch (...) {
    std::lock_guard lock(mutex);
    failure = std::current_exception();
    queue.clear();
    closing = true;
    changed.notify_all();
  }
}

void checkVideoName(const std::filesystem::path& path) {
  if (path == "-") return;  // a pipe: its container is named
  if (!av_guess_format(nullptr, path.c_str(), nullptr))
    throwFileError(ErrorKind::InvalidInput, path.string(),
                   "no video container for this file name (use .mp4, .mov or .mkv)");
}

VideoWriter::VideoWriter(const std::filesystem::path& path, const VideoSettings& settings, MonoAudio audio)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.path = path;
  s.settings = settings;
  s.audio = std::move(audio);
  if (settings.width <= 0 || settings.height <= 0 || settings.width % 2 || settings.height % 2)
    throwFileError(ErrorKind::InvalidInput, path.string(),
                   "a video's sides must be even and positive, not " + std::to_string(settings.width) + "x" +
                       std::to_string(settings.height));
  if (settings.fps <= 0 || settings.fps > 240)
    throwFileError(ErrorKind::InvalidInput, path.string(),
                   "frame rate " + std::to_string(settings.fps) + " is outside 1..240");
  if (settings.live) s.audio = MonoAudio{{}, settings.liveSampleRate};
  if (!settings.container.empty() && settings.container != "fmp4" && settings.container != "nut")
    throwFileError(ErrorKind::InvalidInput, path.string(),
                   "container \"" + settings.container + "\": give fmp4 or nut");
  if (path == "-" && settings.container.empty())
    throwFileError(ErrorKind::InvalidInput, path.string(), "a pipe needs its container named (fmp4 or nut)");
  const bool withSound = settings.live || !s.audio.samples.empty();
  if (withSound && (s.audio.sampleRate < 8000 || s.audio.sampleRate > 192000))
    throwFileError(ErrorKind::InvalidInput, path.string(),
                   "sample rate " + std::to_string(s.audio.sampleRate) + " is outside 8000..192000");
  av_log_set_level(AV_LOG_QUIET);  // every failure is reported as an Error naming the file
  checkVideoName(path);
  const std::string target = path == "-" ? "pipe:1" : path.string();
  const char* container = settings.container == "fmp4" ? "mp4" : settings.container == "nut" ? "nut" : nullptr;
  AVFormatContext* format = nullptr;
  const int r = avformat_alloc_output_context2(&format, nullptr, container, target.c_str());
  if (r < 0 || !format)
    throwFileError(ErrorKind::InvalidInput, path.string(),
                   "no video container for this file name (use .mp4, .mov or .mkv)");
  s.format.reset(format);
  s.openVideo();
  if (withSound) s.openAudio();
  media::checkAv(avio_open(&format->pb, target.c_str(), AVIO_FLAG_WRITE), path, "cannot open for writing");
  AVDictionary* options = nullptr;
  if (settings.container == "fmp4")  // a fragment each key frame, the header first and never rewritten
    av_dict_set(&options, "movflags", "+frag_keyframe+empty_moov+delay_moov+default_base_moof", 0);
  else if (std::strcmp(format->oformat->name, "mp4") == 0 || std::strcmp(format->oformat->name, "mov") == 0)
    av_dict_set(&options, "movflags", "+faststart", 0);  // the index first: plays while it downloads
  const int header = avformat_write_header(format, &options);
  av_dict_free(&options);
  media::checkAv(header, path, "cannot write the header");
  s.headerWritten = true;
  s.worker = std::thread([&s] { s.run(); });
}

VideoWriter::~VideoWriter() {
  {
    std::lock_guard lock(state_->mutex);
    state_->closing = true;
    state_->queue.clear();
  }
  state_->changed.notify_all();
  if (state_->worker.joinable()) state_->worker.join();
}

void VideoWriter::addFrame(Image8 frame, std::vector<int16_t> sound) {
  State& s = *state_;
  const auto start = std::chrono::steady_clock::now();
  std::unique_lock lock(s.mutex);
  s.changed.wait(lock, [&] { return s.closing || s.queue.size() < 3; });
  s.times.waitSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (s.failure) std::rethrow_exception(s.failure);
  if (s.closing) throwFileError(ErrorKind::InvalidInput, s.path.string(), "frame added after finish()");
  s.queue.emplace_back(std::move(frame), std::move(sound));
  lock.unlock();
  s.changed.notify_all();
}

void VideoWriter::finish() {
  State& s = *state_;
  {
    std::lock_guard lock(s.mutex);
    s.closing = true;
  }
  s.changed.notify_all();
  if (s.worker.joinable()) s.worker.join();
  if (s.failure) std::rethrow_exception(s.failure);
  const auto start = std::chrono::steady_clock::now();
  s.draining = true;
  s.encodeAudioUntil(s.audioBase + int64_t(s.audio.samples.size()));
  encode(s.format.get(), s.video, nullptr, s.path);
  if (s.sound.codec) encode(s.format.get(), s.sound, nullptr, s.path);
  media::checkAv(av_write_trailer(s.format.get()), s.path, "cannot write the index");
  media::checkAv(avio_closep(&s.format->pb), s.path, "cannot close");
  s.times.encodeSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

VideoTimes VideoWriter::times() const {
  std::lock_guard lock(state_->mutex);
  return state_->times;
}

void writeWav(const std::filesystem::path& path, const MonoAudio& audio) {
  if (audio.sampleRate < 1000 || audio.sampleRate > 384000)
    throwFileError(ErrorKind::InvalidInput, path.string(),
                   "sample rate " + std::to_string(audio.sampleRate) + " is out of range");
  writeAtomically(path, [&](const std::filesystem::path& tmp) {
    AVFormatContext* raw = nullptr;
    if (avformat_alloc_output_context2(&raw, av_guess_format("wav", nullptr, nullptr), nullptr, tmp.c_str()) < 0 ||
        !raw)
      throwFileError(ErrorKind::MissingFeature, path.string(), "FFmpeg has no WAV writer");
    FormatPtr format(raw);
    AVStream* stream = avformat_new_stream(raw, nullptr);
    if (!stream) throwFileError(ErrorKind::Limit, path.string(), "cannot add an audio stream");
    stream->codecpar->codec_type = AVMEDIA_TYPE_AUDIO;
    stream->codecpar->codec_id = AV_CODEC_ID_PCM_S16LE;
    stream->codecpar->sample_rate = audio.sampleRate;
    stream->codecpar->format = AV_SAMPLE_FMT_S16;
    stream->codecpar->bits_per_coded_sample = 16;
    av_channel_layout_default(&stream->codecpar->ch_layout, 1);
    stream->time_base = {1, audio.sampleRate};
    media::checkAv(avio_open(&raw->pb, tmp.c_str(), AVIO_FLAG_WRITE), path, "cannot open for writing");
    media::checkAv(avformat_write_header(raw, nullptr), path, "cannot write the header");
    PacketPtr packet(av_packet_alloc());
    constexpr size_t kBlock = 4096;
    for (size_t at = 0; at < audio.samples.size(); at += kBlock) {
      const size_t n = std::min(kBlock, audio.samples.size() - at);
      media::checkAv(av_new_packet(packet.get(), int(n * sizeof(int16_t))), path, "audio packet");
      std::memcpy(packet->data, audio.samples.data() + at, n * sizeof(int16_t));
      packet->pts = packet->dts = int64_t(at);
      packet->duration = int64_t(n);
      packet->stream_index = stream->index;
      av_packet_rescale_ts(packet.get(), AVRational{1, audio.sampleRate}, stream->time_base);
      media::checkAv(av_write_frame(raw, packet.get()), path, "writing failed");
      av_packet_unref(packet.get());
    }
    media::checkAv(av_write_trailer(raw), path, "cannot finish the file");
    media::checkAv(avio_closep(&raw->pb), path, "cannot close");
  });
}

}  // namespace facestyler
