#include "media/audio_decode.h"

#include "core/error.h"
#include "core/input_file.h"
#include "media/av_error.h"
#include "media/av_handles.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
#include <libavutil/opt.h>
#include <libswresample/swresample.h>
}

#include <algorithm>
#include <memory>
#include <string>

namespace facestyler {

namespace {

struct InputDeleter {
  void operator()(AVFormatContext* f) const { avformat_close_input(&f); }
};
struct ResamplerDeleter {
  void operator()(SwrContext* s) const { swr_free(&s); }
};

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
    if (!swr_) {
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
  MonoAudio out_;
};

}  // namespace

MonoAudio decodeAudioFile(const std::filesystem::path& path, int sampleRate, double maxSeconds) {
  checkInputFile(path);
  av_log_set_level(AV_LOG_QUIET);  // every failure is reported as an Error naming the file
  AVFormatContext* raw = nullptr;
  media::checkAv(avformat_open_input(&raw, path.c_str(), nullptr, nullptr), path, "cannot open");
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

}  // namespace facestyler
