#include "media/video_reader.h"

#include "core/error.h"
#include "media/internal/av_error.h"
#include "media/internal/av_handles.h"

extern "C" {
#include <libavdevice/avdevice.h>
#include <libavformat/avformat.h>
#include <libavutil/avstring.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <mutex>
#include <vector>

namespace facestyler {

namespace {

struct InputDeleter {
  void operator()(AVFormatContext* f) const { avformat_close_input(&f); }
};
struct ScaleDeleter {
  void operator()(SwsContext* s) const { sws_freeContext(s); }
};

const AVInputFormat* deviceFormat(const std::string& device, const std::string& source) {
  static std::once_flag registered;
  std::call_once(registered, [] { avdevice_register_all(); });
  const AVInputFormat* format = av_find_input_format(device.c_str());
  if (!format)
    throwFileError(ErrorKind::MissingFeature, source,
                   "FFmpeg has no input device \"" + device + "\" (v4l2 for a webcam, lavfi for a generated source)");
  return format;
}

// What a file may be: the containers and codecs cameras, phones and editors
// write. FFmpeg reads hundreds more (subtitle scripts, game formats, old
// codecs); each is parser code a crafted file could reach, so they stay shut.
constexpr const char* kContainers =
    "mov,matroska,avi,flv,mpegts,mpeg,ogg,asf,nut,yuv4mpegpipe,ivf,h264,hevc,m4v,mjpeg,image2,png_pipe,jpeg_pipe,gif";
constexpr const char* kContainersSaid =
    "MP4/MOV, Matroska/WebM, AVI, FLV, MPEG-TS/PS, Ogg, ASF/WMV, NUT, Y4M, IVF, "
    "raw H.264/HEVC/MPEG-4/MJPEG, GIF, PNG and JPEG images";
constexpr const char* kDecoders =
    "h264,hevc,vp8,vp9,libvpx,libvpx-vp9,av1,libdav1d,libaom-av1,mpeg4,msmpeg4v1,msmpeg4v2,msmpeg4,mpeg1video,"
    "mpeg2video,mpegvideo,h263,flv,mjpeg,png,apng,gif,rawvideo,theora,ffv1,prores,dnxhd,wmv1,wmv2,wmv3,vc1,huffyuv,"
    "ffvhuff,utvideo,qtrle,webp";

// The largest frame read: 8K UHD's pixels (a frame's decoding and scaling
// grow with them; a crafted header may claim any size).
constexpr int64_t kMaxPixels = int64_t(7680) * 4320;

// Names the format of a file that opens with no allowed container, from
// FFmpeg's probe of its first bytes (a probe parses no more than a header);
// empty when nothing recognises it.
std::string probedFormat(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> head(std::size_t(1) << 16, 0);
  in.read(reinterpret_cast<char*>(head.data()), std::streamsize(head.size() - AVPROBE_PADDING_SIZE));
  AVProbeData probe{};
  probe.filename = path.c_str();
  probe.buf = head.data();
  probe.buf_size = int(in.gcount());
  const AVInputFormat* format = av_probe_input_format(&probe, 1);
  if (!format) return {};
  return format->long_name ? format->long_name : format->name;
}

}  // namespace

VideoSourceName parseVideoSource(const std::string& source) {
  for (const char* device : {"v4l2", "lavfi", "video4linux2"}) {
    const std::string prefix = std::string(device) + ":";
    if (source.rfind(prefix, 0) == 0) return {device, source.substr(prefix.size())};
  }
  return {"", source};
}

struct VideoReader::State {
  std::string source;
  VideoReadOptions options;
  VideoSourceInfo info;
  std::unique_ptr<AVFormatContext, InputDeleter> format;
  media::CodecPtr decoder;
  std::unique_ptr<SwsContext, ScaleDeleter> scale;
  media::PacketPtr packet{av_packet_alloc()};
  media::FramePtr frame{av_frame_alloc()};
  media::FramePtr converted;  // the work size, RGBA, padded rows
  int stream = -1;
  long long delivered = 0, skipped = 0;
  int skippedInARow = 0;
  int64_t startPts = AV_NOPTS_VALUE;
  bool flushed = false, ended = false;

  [[noreturn]] void fail(std::string_view what, int code) const {
    media::throwAvError(source, std::string(what) + " (frame " + std::to_string(delivered) + ")", code);
  }
  void skip(int code) {
    ++skipped;
    if (++skippedInARow > options.maxSkippedInARow) fail("the video stream is corrupt", code);
  }
  bool receive(VideoFrame& out);
};

VideoReader::VideoReader(const std::string& source, const VideoReadOptions& options)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.source = source;
  s.options = options;
  av_log_set_level(AV_LOG_QUIET);  // every failure is reported as an Error naming the source
  const VideoSourceName name = parseVideoSource(source);
  const AVInputFormat* inputFormat = name.device.empty() ? nullptr : deviceFormat(name.device, source);
  if (name.device.empty()) {
    std::error_code ec;
    if (!std::filesystem::exists(name.url, ec) && name.url.find('%') == std::string::npos)
      throwFileError(ErrorKind::Io, source, "no such file");
  }
  AVFormatContext* raw = nullptr;
  // A file may only read files (a playlist inside one reaches no network).
  AVDictionary* open = nullptr;
  if (name.device.empty()) {
    av_dict_set(&open, "protocol_whitelist", "file,pipe", 0);
    av_dict_set(&open, "format_whitelist", kContainers, 0);
  }
  av_dict_set(&open, "codec_whitelist", kDecoders, 0);  // the decoders the stream probe may open
  const int opened = avformat_open_input(&raw, name.url.c_str(), inputFormat, &open);
  av_dict_free(&open);
  if (opened == AVERROR(EINVAL) && name.device.empty() && name.url.find('%') == std::string::npos) {
    const std::string probed = probedFormat(name.url);
    const std::string reads = std::string(" (Face Styler reads ") + kContainersSaid + ")";
    if (probed.empty()) throwFileError(ErrorKind::Format, source, "is not a video" + reads);
    throwFileError(ErrorKind::InvalidInput, source,
                   "holds no video stream it reads: it is a " + probed + " file" + reads);
  }
  media::checkAv(opened, source, "cannot open");
  s.format.reset(raw);
  // The stream probe decodes a frame of each stream: no larger than what is read.
  std::vector<AVDictionary*> probeOptions(raw->nb_streams, nullptr);
  for (AVDictionary*& d : probeOptions) av_dict_set_int(&d, "max_pixels", kMaxPixels, 0);
  const int probed = avformat_find_stream_info(raw, probeOptions.data());
  for (AVDictionary*& d : probeOptions) av_dict_free(&d);
  media::checkAv(probed, source, "cannot read the streams");
  s.stream = av_find_best_stream(raw, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (s.stream < 0) throwFileError(ErrorKind::InvalidInput, source, "holds no video stream");
  s.info.hasAudio = av_find_best_stream(raw, AVMEDIA_TYPE_AUDIO, -1, -1, nullptr, 0) >= 0;
  s.info.live = inputFormat && (inputFormat->flags & AVFMT_NOFILE) && name.device != "lavfi";
  const AVStream* st = raw->streams[s.stream];
  const AVCodecParameters* p = st->codecpar;
  s.info.codec = avcodec_get_name(p->codec_id);
  s.info.width = p->width;
  s.info.height = p->height;
  if (p->width <= 0 || p->height <= 0 || p->width > 16384 || p->height > 16384 ||
      int64_t(p->width) * p->height > kMaxPixels)
    throwFileError(ErrorKind::InvalidInput, source,
                   "its video is " + std::to_string(p->width) + "x" + std::to_string(p->height) +
                       " (1 to 16384 pixels a side and 8K UHD's 7680x4320 pixels in all are read; a frame too "
                       "large to decode shows as 0x0)");
  AVRational rate = st->avg_frame_rate.num > 0 && st->avg_frame_rate.den > 0 ? st->avg_frame_rate : st->r_frame_rate;
  s.info.fps = rate.num > 0 && rate.den > 0 ? av_q2d(rate) : 25.0;
  if (!(s.info.fps > 0.5 && s.info.fps < 1000.0)) s.info.fps = 25.0;
  if (raw->duration > 0) s.info.durationSeconds = double(raw->duration) / AV_TIME_BASE;
  if (st->nb_frames > 0) s.info.frameCountEstimate = st->nb_frames;
  else if (s.info.durationSeconds > 0)
    s.info.frameCountEstimate = std::llround(s.info.durationSeconds * s.info.fps);

  const AVCodec* codec = avcodec_find_decoder(p->codec_id);
  if (!codec) throwFileError(ErrorKind::MissingFeature, source, "no decoder for its " + s.info.codec + " video");
  if (av_match_list(codec->name, kDecoders, ',') <= 0)
    throwFileError(ErrorKind::MissingFeature, source,
                   "its " + s.info.codec +
                       " video is not a codec Face Styler decodes (it decodes H.264, HEVC, VP8, "
                       "VP9, AV1, MPEG-1/2/4, H.263, MJPEG, Theora, WMV, FFV1, ProRes, DNxHD and still images)");
  s.decoder.reset(avcodec_alloc_context3(codec));
  media::checkAv(avcodec_parameters_to_context(s.decoder.get(), p), source, "video parameters");
  s.decoder->pkt_timebase = st->time_base;
  AVDictionary* decoderOptions = nullptr;
  av_dict_set_int(&decoderOptions, "max_pixels", kMaxPixels, 0);  // a stream may grow midway
  const int decoderOpened = avcodec_open2(s.decoder.get(), codec, &decoderOptions);
  av_dict_free(&decoderOptions);
  media::checkAv(decoderOpened, source, "cannot open the video decoder");

  const double shrink =
      options.maxSide > 0 ? std::min(1.0, double(options.maxSide) / double(std::max(p->width, p->height))) : 1.0;
  s.info.workWidth = std::max(2, int(std::lround(p->width * shrink)));
  s.info.workHeight = std::max(2, int(std::lround(p->height * shrink)));
}

VideoReader::~VideoReader() = default;

const VideoSourceInfo& VideoReader::info() const { return state_->info; }
long long VideoReader::skippedPackets() const { return state_->skipped; }

bool VideoReader::State::receive(VideoFrame& out) {
  const int r = avcodec_receive_frame(decoder.get(), frame.get());
  if (r == AVERROR(EAGAIN)) return false;
  if (r == AVERROR_EOF) {
    ended = true;
    return false;
  }
  if (r == AVERROR_INVALIDDATA) {
    skip(r);
    return false;
  }
  if (r < 0) fail("cannot decode the video", r);
  skippedInARow = 0;
  AVFrame* f = frame.get();
  if (f->width <= 0 || f->height <= 0) {
    av_frame_unref(f);
    return false;
  }
  // A stream may change size midway: the scaler follows, the output keeps the work size.
  scale.reset(sws_getCachedContext(scale.release(), f->width, f->height, AVPixelFormat(f->format), info.workWidth,
                                   info.workHeight, AV_PIX_FMT_RGBA, SWS_AREA, nullptr, nullptr, nullptr));
  if (!scale) throwFileError(ErrorKind::Format, source, "cannot convert its pixel format");
  // swscale's vector paths may write a few pixels past a row's end: it
  // converts into FFmpeg's own padded, aligned image, then rows are copied.
  if (!converted) {
    converted.reset(av_frame_alloc());
    converted->format = AV_PIX_FMT_RGBA;
    converted->width = info.workWidth;
    converted->height = info.workHeight;
    if (av_frame_get_buffer(converted.get(), 64) < 0) fail("out of memory for a frame", AVERROR(ENOMEM));
  }
  sws_scale(scale.get(), f->data, f->linesize, 0, f->height, converted->data, converted->linesize);
  out.image = Image8(info.workWidth, info.workHeight);
  const std::size_t row = std::size_t(info.workWidth) * 4;
  for (int y = 0; y < info.workHeight; ++y)
    std::memcpy(out.image.pixels.data() + std::size_t(y) * row,
                converted->data[0] + std::ptrdiff_t(y) * converted->linesize[0], row);
  const int64_t pts = f->best_effort_timestamp;
  const AVStream* st = format->streams[stream];
  if (pts != AV_NOPTS_VALUE && startPts == AV_NOPTS_VALUE) startPts = pts;
  out.seconds = pts != AV_NOPTS_VALUE ? double(pts - startPts) * av_q2d(st->time_base) : double(delivered) / info.fps;
  out.index = delivered++;
  av_frame_unref(f);
  return true;
}

bool VideoReader::next(VideoFrame& out) {
  State& s = *state_;
  if (s.options.maxFrames > 0 && s.delivered >= s.options.maxFrames) return false;
  for (;;) {
    if (s.ended) return false;
    if (s.receive(out)) return true;
    if (s.ended) return false;
    if (s.flushed) continue;  // draining: receive until EOF
    const int r = av_read_frame(s.format.get(), s.packet.get());
    if (r == AVERROR_EOF) {
      s.flushed = true;
      avcodec_send_packet(s.decoder.get(), nullptr);
      continue;
    }
    if (r == AVERROR_INVALIDDATA) {
      s.skip(r);
      continue;
    }
    if (r < 0) s.fail(s.info.live ? "the device stopped delivering frames" : "cannot read", r);
    if (s.packet->stream_index == s.stream) {
      const int sent = avcodec_send_packet(s.decoder.get(), s.packet.get());
      if (sent == AVERROR_INVALIDDATA) s.skip(sent);
      else if (sent < 0 && sent != AVERROR(EAGAIN))
        s.fail("cannot decode the video", sent);
    }
    av_packet_unref(s.packet.get());
  }
}

}  // namespace facestyler
