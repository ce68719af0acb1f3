// Reading video with FFmpeg's libraries, frame by frame: any file libavformat
// opens (MP4, MKV, WebM, an image sequence "frames/%05d.png", ...) and, with
// a prefix, a capture device through libavdevice: "v4l2:/dev/video0" (a
// webcam), "lavfi:testsrc2=size=640x480:rate=25" (a generated source). Frames
// come decoded to RGBA at a working size (the source's, or smaller so its
// longer side fits `maxSide`), each with its presentation time.
#pragma once

#include "image/image.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace facestyler {

struct VideoSourceInfo {
  int width = 0, height = 0;          // the source's frame size
  int workWidth = 0, workHeight = 0;  // the frames as handed out
  double fps = 0.0;                   // the stream's average (or nominal) rate; 25 when it states none
  double durationSeconds = 0.0;       // 0 when unknown (a device, a pipe)
  long long frameCountEstimate = 0;   // 0 when unknown
  bool live = false;                  // a capture device: no end of its own
  bool hasAudio = false;
  std::string codec;  // FFmpeg's name for the video codec
};

struct VideoFrame {
  Image8 image;          // RGBA, workWidth x workHeight
  double seconds = 0.0;  // presentation time from the stream's start
  long long index = 0;   // 0, 1, 2 ... in decoding order
};

struct VideoReadOptions {
  int maxSide = 0;          // 0: the source's size; else frames are scaled down to fit it
  long long maxFrames = 0;  // 0: all
  // Corrupt packets the decoder can go past are skipped and counted; more than
  // this many in a row is an error naming the file and the frame.
  int maxSkippedInARow = 25;
};

class VideoReader {
public:
  // Throws facestyler::Error naming `source` if it cannot be opened, holds no
  // video stream (an audio-only file), or has no decoder.
  explicit VideoReader(const std::string& source, const VideoReadOptions& options = {});
  ~VideoReader();
  VideoReader(const VideoReader&) = delete;
  VideoReader& operator=(const VideoReader&) = delete;

  const VideoSourceInfo& info() const;
  // The next frame, or false at the end of the stream. Throws naming the
  // source and the frame when the stream cannot be read on (a device that
  // went away, a corrupt stream past what can be skipped).
  bool next(VideoFrame& frame);
  long long skippedPackets() const;  // corrupt packets passed over so far

private:
  struct State;
  std::unique_ptr<State> state_;
};

// "v4l2:/dev/video0" -> {"v4l2", "/dev/video0"}; a plain path -> {"", path}.
struct VideoSourceName {
  std::string device;  // libavdevice's input format name, or empty for a file
  std::string url;
};
VideoSourceName parseVideoSource(const std::string& source);

}  // namespace facestyler
