#include "media/animated_webp.h"

#include "core/atomic_file.h"
#include "core/error.h"

#include <webp/encode.h>
#include <webp/mux.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <span>
#include <string>

namespace facestyler {

struct AnimatedWebpWriter::State {
  std::filesystem::path path;
  AnimatedWebpSettings settings;
  WebPAnimEncoder* encoder = nullptr;
  WebPConfig config{};
  int frames = 0;
};

namespace {

int timestampMs(int frame, double fps) { return int(std::lround(1000.0 * frame / fps)); }

}  // namespace

bool isAnimatedWebpName(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".webp";
}

AnimatedWebpWriter::AnimatedWebpWriter(std::filesystem::path path, const AnimatedWebpSettings& settings)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.path = std::move(path);
  s.settings = settings;
  if (settings.width <= 0 || settings.height <= 0 || settings.width > WEBP_MAX_DIMENSION ||
      settings.height > WEBP_MAX_DIMENSION || !(settings.fps > 0.0))
    throwFileError(ErrorKind::InvalidInput, s.path.string(),
                   "an animated WebP is at most " + std::to_string(WEBP_MAX_DIMENSION) +
                       " pixels a side, at a positive frame rate");
  WebPAnimEncoderOptions options;
  if (!WebPAnimEncoderOptionsInit(&options) || !WebPConfigInit(&s.config))
    throwFileError(ErrorKind::Io, s.path.string(), "libwebp's encoder does not match its header");
  options.anim_params.loop_count = 0;  // for ever
  options.allow_mixed = 0;
  s.config.quality = std::clamp(settings.quality, 0.0f, 100.0f);
  s.config.method = 4;
  s.encoder = WebPAnimEncoderNew(settings.width, settings.height, &options);
  if (!s.encoder) throwFileError(ErrorKind::Io, s.path.string(), "libwebp could not start an animation");
}

AnimatedWebpWriter::~AnimatedWebpWriter() {
  if (state_ && state_->encoder) WebPAnimEncoderDelete(state_->encoder);
}

void AnimatedWebpWriter::addFrame(const Image8& frame) {
  State& s = *state_;
  if (int(frame.width) != s.settings.width || int(frame.height) != s.settings.height ||
      frame.pixels.size() != size_t(frame.width) * size_t(frame.height) * 4)
    throwFileError(ErrorKind::InvalidInput, s.path.string(), "a frame is not the animation's size or not RGBA");
  WebPPicture picture;
  if (!WebPPictureInit(&picture)) throwFileError(ErrorKind::Io, s.path.string(), "libwebp: no picture");
  picture.width = s.settings.width;
  picture.height = s.settings.height;
  picture.use_argb = 1;
  const bool imported = WebPPictureImportRGBA(&picture, frame.pixels.data(), s.settings.width * 4) != 0;
  const bool added =
      imported && WebPAnimEncoderAdd(s.encoder, &picture, timestampMs(s.frames, s.settings.fps), &s.config) != 0;
  WebPPictureFree(&picture);
  if (!added)
    throwFileError(ErrorKind::Io, s.path.string(),
                   "libwebp could not encode frame " + std::to_string(s.frames) + ": " +
                       (WebPAnimEncoderGetError(s.encoder) ? WebPAnimEncoderGetError(s.encoder) : "out of memory"));
  ++s.frames;
}

void AnimatedWebpWriter::finish() {
  State& s = *state_;
  if (s.frames == 0) throwFileError(ErrorKind::InvalidInput, s.path.string(), "an animation needs a frame");
  WebPData data;
  WebPDataInit(&data);
  const bool assembled = WebPAnimEncoderAdd(s.encoder, nullptr, timestampMs(s.frames, s.settings.fps), nullptr) &&
                         WebPAnimEncoderAssemble(s.encoder, &data);
  if (!assembled) {
    WebPDataClear(&data);
    throwFileError(ErrorKind::Io, s.path.string(), "libwebp could not assemble the animation");
  }
  try {
    writeBytesAtomically(s.path, std::span(reinterpret_cast<const std::byte*>(data.bytes), data.size));
  } catch (...) {
    WebPDataClear(&data);
    throw;
  }
  WebPDataClear(&data);
}

}  // namespace facestyler
