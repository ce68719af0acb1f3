#include "media/internal/media_probe.h"

#include "core/error.h"
#include "media/internal/av_error.h"
#include "media/internal/av_handles.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
}

#include <algorithm>
#include <memory>
#include <utility>

namespace facestyler {

namespace {

struct InputDeleter {
  void operator()(AVFormatContext* f) const { avformat_close_input(&f); }
};

// Appends the decoder's frames (channels averaged), noting the first one's time.
void takeAudio(AVCodecContext* decoder, AVFrame* frame, const AVStream* stream, ProbedMedia& out, bool& started,
               const std::filesystem::path& path) {
  for (;;) {
    const int r = avcodec_receive_frame(decoder, frame);
    if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
    media::checkAv(r, path, "cannot decode the audio");
    if (!started) {
      const int64_t pts = frame->best_effort_timestamp != AV_NOPTS_VALUE ? frame->best_effort_timestamp : 0;
      out.audioStartSeconds = double(pts) * av_q2d(stream->time_base);
      started = true;
    }
    const int channels = std::max(1, frame->ch_layout.nb_channels);
    for (int i = 0; i < frame->nb_samples; ++i) {
      double sum = 0.0;
      for (int c = 0; c < channels; ++c) {
        const bool planar = av_sample_fmt_is_planar(AVSampleFormat(frame->format));
        const uint8_t* base = planar ? frame->extended_data[c] : frame->extended_data[0];
        const int index = planar ? i : i * channels + c;
        switch (frame->format) {
          case AV_SAMPLE_FMT_FLT:
          case AV_SAMPLE_FMT_FLTP: sum += reinterpret_cast<const float*>(base)[index]; break;
          case AV_SAMPLE_FMT_S16:
          case AV_SAMPLE_FMT_S16P: sum += reinterpret_cast<const int16_t*>(base)[index] / 32768.0; break;
          case AV_SAMPLE_FMT_S32:
          case AV_SAMPLE_FMT_S32P: sum += reinterpret_cast<const int32_t*>(base)[index] / 2147483648.0; break;
          default: throwFileError(ErrorKind::Format, path.string(), "unsupported decoded sample format");
        }
      }
      out.audio.push_back(float(sum / channels));
    }
    av_frame_unref(frame);
  }
}

// Appends the mean luma of each decoded frame, keyed by its presentation time.
void takeVideo(AVCodecContext* decoder, AVFrame* frame, std::vector<std::pair<int64_t, double>>& luma,
               const std::filesystem::path& path) {
  for (;;) {
    const int r = avcodec_receive_frame(decoder, frame);
    if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
    media::checkAv(r, path, "cannot decode the video");
    if (frame->format != AV_PIX_FMT_YUV420P && frame->format != AV_PIX_FMT_YUVJ420P &&
        frame->format != AV_PIX_FMT_YUV444P)
      throwFileError(ErrorKind::Format, path.string(), "unsupported decoded pixel format");
    double sum = 0.0;
    for (int y = 0; y < frame->height; ++y) {
      const uint8_t* row = frame->data[0] + ptrdiff_t(y) * frame->linesize[0];
      for (int x = 0; x < frame->width; ++x) sum += row[x];
    }
    luma.emplace_back(frame->best_effort_timestamp, sum / std::max(1, frame->width * frame->height));
    av_frame_unref(frame);
  }
}

}  // namespace

ProbedMedia probeMedia(const std::filesystem::path& path) {
  av_log_set_level(AV_LOG_QUIET);  // every failure is reported as an Error naming the file
  AVFormatContext* raw = nullptr;
  media::checkAv(avformat_open_input(&raw, path.c_str(), nullptr, nullptr), path, "cannot open");
  std::unique_ptr<AVFormatContext, InputDeleter> format(raw);
  media::checkAv(avformat_find_stream_info(raw, nullptr), path, "cannot read the streams");
  ProbedMedia out;
  const int videoIndex = av_find_best_stream(raw, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  const int audioIndex = av_find_best_stream(raw, AVMEDIA_TYPE_AUDIO, -1, -1, nullptr, 0);
  if (videoIndex >= 0) {
    const AVCodecParameters* p = raw->streams[videoIndex]->codecpar;
    out.videoCodec = avcodec_get_name(p->codec_id);
    out.width = p->width;
    out.height = p->height;
  }
  media::CodecPtr decoder, videoDecoder;
  if (videoIndex >= 0) {
    const AVCodecParameters* p = raw->streams[videoIndex]->codecpar;
    const AVCodec* codec = avcodec_find_decoder(p->codec_id);
    if (!codec)
      throwFileError(ErrorKind::MissingFeature, path.string(), "no decoder for its " + out.videoCodec + " video");
    videoDecoder.reset(avcodec_alloc_context3(codec));
    media::checkAv(avcodec_parameters_to_context(videoDecoder.get(), p), path, "video parameters");
    videoDecoder->pkt_timebase = raw->streams[videoIndex]->time_base;
    media::checkAv(avcodec_open2(videoDecoder.get(), codec, nullptr), path, "cannot open the video decoder");
  }
  std::vector<std::pair<int64_t, double>> luma;
  if (audioIndex >= 0) {
    const AVCodecParameters* p = raw->streams[audioIndex]->codecpar;
    out.audioCodec = avcodec_get_name(p->codec_id);
    out.sampleRate = p->sample_rate;
    const AVCodec* codec = avcodec_find_decoder(p->codec_id);
    if (!codec)
      throwFileError(ErrorKind::MissingFeature, path.string(), "no decoder for its " + out.audioCodec + " audio");
    decoder.reset(avcodec_alloc_context3(codec));
    media::checkAv(avcodec_parameters_to_context(decoder.get(), p), path, "audio parameters");
    decoder->pkt_timebase = raw->streams[audioIndex]->time_base;
    media::checkAv(avcodec_open2(decoder.get(), codec, nullptr), path, "cannot open the audio decoder");
  }
  media::PacketPtr packet(av_packet_alloc());
  media::FramePtr frame(av_frame_alloc());
  bool started = false;
  for (;;) {
    const int r = av_read_frame(raw, packet.get());
    if (r == AVERROR_EOF) break;
    media::checkAv(r, path, "cannot read");
    if (packet->stream_index == videoIndex && packet->pts != AV_NOPTS_VALUE) {
      out.videoFrameSeconds.push_back(double(packet->pts) * av_q2d(raw->streams[videoIndex]->time_base));
      media::checkAv(avcodec_send_packet(videoDecoder.get(), packet.get()), path, "cannot decode the video");
      takeVideo(videoDecoder.get(), frame.get(), luma, path);
    } else if (packet->stream_index == audioIndex && decoder) {
      media::checkAv(avcodec_send_packet(decoder.get(), packet.get()), path, "cannot decode the audio");
      takeAudio(decoder.get(), frame.get(), raw->streams[audioIndex], out, started, path);
    }
    av_packet_unref(packet.get());
  }
  if (decoder) {
    media::checkAv(avcodec_send_packet(decoder.get(), nullptr), path, "cannot decode the audio");
    takeAudio(decoder.get(), frame.get(), raw->streams[audioIndex], out, started, path);
  }
  if (videoDecoder) {
    media::checkAv(avcodec_send_packet(videoDecoder.get(), nullptr), path, "cannot decode the video");
    takeVideo(videoDecoder.get(), frame.get(), luma, path);
  }
  std::sort(out.videoFrameSeconds.begin(), out.videoFrameSeconds.end());
  std::sort(luma.begin(), luma.end());
  for (const auto& [pts, y] : luma) out.videoFrameLuma.push_back(y);
  return out;
}

}  // namespace facestyler
