#include "media/audio_decode.h"

#include "core/error.h"
#include "core/input_file.h"
#include "media/internal/av_error.h"
#include "media/internal/av_handles.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
#include <libavutil/dict.h>
#include <libavutil/opt.h>
#include <libswresample/swresample.h>
}

#include <algorithm>
#include <memory>
#include <string>

namespace facestyler {

namespace {

constexpr const char* kReadableFormats =
    "wav,w64,rf64,mp3,ogg,flac,mov,mp4,m4a,3gp,matroska,webm,aac,loas,aiff,au,caf,amr,amrnb,amrwb,ape,wv,tta,mpc,"
    "mpc8,asf,avi,flv,mpegts,mpeg,ac3,eac3,dts,truehd,voc,gsm,ircam,sox,oma,shn,tak,xwma,dsf,nistsphere";

struct InputDeleter {
  void operator()(AVFormatContext* f) const { avformat_close_input(&f); }
};
struct ResamplerDeleter {
  void operator()(SwrContext* s) const { swr_free(&s); }
};

// What the resampler is asked to take: a rate of a few hundred million hertz
// in a header would have it build its filter for minutes.
constexpr int kLowestRate = 1000, kHighestRate = 768000, kMostChannels = 64;

void checkSound(const std::filesystem::path& path, int rate, int channels) {
  if (rate < kLowestRate || rate > kHighestRate)
    throwFileError(ErrorKind::Format, path.string(),
                   "its sound's sample rate (" + std::to_string(rate) + " Hz) is outside " +
                       std::to_string(kLowestRate) + "-" + std::to_string(kHighestRate) + " Hz");
  if (channels > kMostChannels)
    throwFileError(ErrorKind::Format, path.string(),
                   "its sound has " + std::to_string(channels) + " channels (at most " + std::to_string(kMostChannels) +
                       " are read)");
}

class Decoding {
public:
  Decoding(const std::filesystem::path& path, int rate, double maxSeconds)
      : path_(path), rate_(rate), maxSamples_(size_t(maxSeconds * rate)) {}

  // Converts every frame the decoder has ready (nullptr frame: flush the resampler).
  void drain(AVCodecContext* decoder, AVFrame* frame) {
    for (;;) {
      const int r = avcodec_receive_frame(decoder, frame);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      media::checkAv(r, path_, "cannot decode the audio");
      convert(frame);
      av_frame_unref(frame);
    }
  }

  void convert(const AVFrame* frame) {
    if (frame) checkSound(path_, frame->sample_rate, frame->ch_layout.nb_channels);
    if (frame && swr_ && (frame->sample_rate != inRate_ || frame->ch_layout.nb_channels != inChannels_))
      throwFileError(ErrorKind::Format, path_.string(), "changes its sample rate or channels mid-stream");
    if (!swr_) {
      inRate_ = frame->sample_rate;
      inChannels_ = frame->ch_layout.nb_channels;
      SwrContext* s = nullptr;
      AVChannelLayout mono = AV_CHANNEL_LAYOUT_MONO;
      AVChannelLayout in{};
      if (frame->ch_layout.order == AV_CHANNEL_ORDER_UNSPEC || frame->ch_layout.nb_channels <= 0)
        av_channel_layout_default(&in, std::max(1, frame->ch_layout.nb_channels));
      else
        media::checkAv(av_channel_layout_copy(&in, &frame->ch_layout), path_, "cannot read its channel layout");
      const int made = swr_alloc_set_opts2(&s, &mono, AV_SAMPLE_FMT_S16, rate_, &in, AVSampleFormat(frame->format),
                                           frame->sample_rate, 0, nullptr);
      av_channel_layout_uninit(&in);
      media::checkAv(made, path_, "cannot convert its audio");
      swr_.reset(s);
      media::checkAv(swr_init(s), path_, "cannot convert its audio");
    }
    const int inSamples = frame ? frame->nb_samples : 0;
    const int room = swr_get_out_samples(swr_.get(), inSamples);
    if (room <= 0) return;
    const size_t at = out_.samples.size();
    out_.samples.resize(at + size_t(room));
    auto* dst = reinterpret_cast<uint8_t*>(out_.samples.data() + at);
    const int got = swr_convert(swr_.get(), &dst, room,
                                frame ? const_cast<const uint8_t**>(frame->extended_data) : nullptr, inSamples);
    media::checkAv(got, path_, "cannot convert its audio");
    out_.samples.resize(at + size_t(got));
    if (out_.samples.size() > maxSamples_)
      throwFileError(ErrorKind::Limit, path_.string(),
                     "is longer than " + std::to_string(int(double(maxSamples_) / rate_)) + " s of sound");
  }

  void finish() {
    if (swr_) convert(nullptr);
  }

  MonoAudio take() {
    out_.sampleRate = rate_;
    return std::move(out_);
  }

private:
  std::filesystem::path path_;
  int rate_;
  size_t maxSamples_;
  std::unique_ptr<SwrContext, ResamplerDeleter> swr_;
  int inRate_ = 0, inChannels_ = 0;
  MonoAudio out_;
};

}  // namespace

MonoAudio decodeAudioFile(const std::filesystem::path& path, int sampleRate, double maxSeconds) {
  checkInputFile(path);
  av_log_set_level(AV_LOG_QUIET);  // every failure is reported as an Error naming the file
  AVFormatContext* raw = nullptr;
  // Containers that hold their own sound, read from this one file: not a
  // playlist or manifest (HLS, DASH, concat, SDP) that would make FFmpeg open
  // other files or the network.
  AVDictionary* open = nullptr;
  av_dict_set(&open, "format_whitelist", kReadableFormats, 0);
  av_dict_set(&open, "protocol_whitelist", "file", 0);
  const int opened = avformat_open_input(&raw, path.c_str(), nullptr, &open);
  av_dict_free(&open);
  if (opened == AVERROR(EINVAL))
    throwFileError(ErrorKind::Format, path.string(),
                   "is not a sound file read here (WAV, MP3, Ogg, FLAC, MP4/M4A, Matroska/WebM, AAC, AIFF, ...)");
  media::checkAv(opened, path, "cannot open");
  std::unique_ptr<AVFormatContext, InputDeleter> format(raw);
  media::checkAv(avformat_find_stream_info(raw, nullptr), path, "cannot read the streams");
  const int index = av_find_best_stream(raw, AVMEDIA_TYPE_AUDIO, -1, -1, nullptr, 0);
  if (index < 0) throwFileError(ErrorKind::Format, path.string(), "holds no audio stream");
  const AVCodecParameters* p = raw->streams[index]->codecpar;
  const AVCodec* codec = avcodec_find_decoder(p->codec_id);
  if (!codec)
    throwFileError(ErrorKind::MissingFeature, path.string(),
                   std::string("no decoder for its ") + avcodec_get_name(p->codec_id) + " audio");
  media::CodecPtr decoder(avcodec_alloc_context3(codec));
  if (p->sample_rate > 0) checkSound(path, p->sample_rate, p->ch_layout.nb_channels);  // 0: known once decoded
  media::checkAv(avcodec_parameters_to_context(decoder.get(), p), path, "audio parameters");
  decoder->pkt_timebase = raw->streams[index]->time_base;
  media::checkAv(avcodec_open2(decoder.get(), codec, nullptr), path, "cannot open the audio decoder");
  media::PacketPtr packet(av_packet_alloc());
  media::FramePtr frame(av_frame_alloc());
  Decoding decoding(path, sampleRate, maxSeconds);
  for (;;) {
    const int r = av_read_frame(raw, packet.get());
    if (r == AVERROR_EOF) break;
    media::checkAv(r, path, "cannot read");
    if (packet->stream_index == index) {
      media::checkAv(avcodec_send_packet(decoder.get(), packet.get()), path, "cannot decode the audio");
      decoding.drain(decoder.get(), frame.get());
    }
    av_packet_unref(packet.get());
  }
  media::checkAv(avcodec_send_packet(decoder.get(), nullptr), path, "cannot decode the audio");
  decoding.drain(decoder.get(), frame.get());
  decoding.finish();
  MonoAudio audio = decoding.take();
  if (audio.samples.empty()) throwFileError(ErrorKind::Format, path.string(), "holds no decodable sound");
  return audio;
}

MonoAudio resampled(const MonoAudio& audio, int sampleRate) {
  if (audio.sampleRate == sampleRate) return audio;
  SwrContext* raw = nullptr;
  AVChannelLayout mono = AV_CHANNEL_LAYOUT_MONO;
  if (swr_alloc_set_opts2(&raw, &mono, AV_SAMPLE_FMT_S16, sampleRate, &mono, AV_SAMPLE_FMT_S16, audio.sampleRate, 0,
                          nullptr) < 0 ||
      swr_init(raw) < 0) {
    swr_free(&raw);
    throw Error(ErrorKind::InvalidInput, "cannot resample sound from " + std::to_string(audio.sampleRate) + " Hz to " +
                                             std::to_string(sampleRate) + " Hz");
  }
  std::unique_ptr<SwrContext, ResamplerDeleter> swr(raw);
  MonoAudio out;
  out.sampleRate = sampleRate;
  out.samples.resize(size_t(swr_get_out_samples(raw, int(audio.samples.size()))) + 64);
  auto* dst = reinterpret_cast<uint8_t*>(out.samples.data());
  const auto* src = reinterpret_cast<const uint8_t*>(audio.samples.data());
  const int got = swr_convert(raw, &dst, int(out.samples.size()), &src, int(audio.samples.size()));
  if (got < 0) throw Error(ErrorKind::InvalidInput, "cannot resample sound");
  size_t total = size_t(got);
  dst = reinterpret_cast<uint8_t*>(out.samples.data() + total);
  const int tail = swr_convert(raw, &dst, int(out.samples.size() - total), nullptr, 0);  // the filter's delay
  if (tail > 0) total += size_t(tail);
  out.samples.resize(total);
  return out;
}

}  // namespace facestyler
