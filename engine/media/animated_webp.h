// An animated WebP (libwebpmux's WebPAnimEncoder): the frames of a short clip
// as one image a web page or a README shows moving, without a video player.
#pragma once

#include "image/image.h"

#include <filesystem>
#include <memory>

namespace facestyler {

struct AnimatedWebpSettings {
  int width = 0, height = 0;  // every frame's size
  double fps = 25.0;
  float quality = 80.0f;  // lossy, 0-100
};

class AnimatedWebpWriter {
public:
  AnimatedWebpWriter(std::filesystem::path path, const AnimatedWebpSettings& settings);
  ~AnimatedWebpWriter();
  AnimatedWebpWriter(const AnimatedWebpWriter&) = delete;
  AnimatedWebpWriter& operator=(const AnimatedWebpWriter&) = delete;

  // Frame n (RGBA, the settings' size), shown for 1/fps s.
  void addFrame(const Image8& frame);
  // Assembles the animation and writes it atomically to the path. Throws
  // facestyler::Error naming the file.
  void finish();

private:
  struct State;
  std::unique_ptr<State> state_;
};

// Whether `path` names an animated WebP (its extension is .webp).
bool isAnimatedWebpName(const std::filesystem::path& path);

}  // namespace facestyler
