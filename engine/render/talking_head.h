// The whole scene the player shows: the blurred environment behind the
// animated head (skin, eyes, hair), seen by an orbiting camera.
#pragma once

#include "render/animated_head.h"
#include "render/environment.h"
#include "gpu/render_pass.h"

#include <memory>
#include <optional>

namespace facestyler {

// Behind the head where no environment is shown (the player's and the viewer's clear colour).
inline constexpr glm::vec4 kSceneBackground{0.16f, 0.18f, 0.22f, 1.0f};

struct OrbitCamera {
  float yaw = 0.0f;     // radians, positive: towards the person's left
  float pitch = 0.05f;  // radians, positive: from above
  float zoom = 1.0f;    // > 1 closer
  float fovDegrees = 30.0f;
  glm::mat4 viewProj(float aspect, const glm::vec3& center, float radius) const;
};

struct SceneOptions {
  bool textured = true;
  bool environment = true;  // draw the environment (when one is loaded)
  bool hair = true;
  bool bust = true;  // neck and shoulders under the head (false: the head alone)
  TextureMode textures = TextureMode::Cached;
};

class TalkingHead {
public:
  TalkingHead(gpu::Context& ctx, const HeadAssets& assets, const AnimationRig& rig, VkFormat colorFormat,
              VkFormat depthFormat, uint32_t framesInFlight);

  Environment& environment() { return environment_; }
  AnimatedHead& head() { return head_; }
  OrbitCamera& camera() { return camera_; }
  SceneOptions& options() { return options_; }
  // A camera of the caller's instead of the orbit (a video's, to re-perform
  // it); empty: the orbit again.
  void setViewProj(std::optional<glm::mat4> viewProj) { viewProj_ = viewProj; }

  // Starts the frame's rendering pass over `color` + `depth`: the environment
  // (blurred once, then copied each frame; the colour image needs TRANSFER_DST
  // usage) or the clear colour behind; standard-mode texture uploads first.
  void begin(VkCommandBuffer cmd, VkExtent2D extent, const gpu::Attachment& color, const gpu::Attachment& depth,
             const glm::vec4& clearColor);
  // Inside the pass: the head.
  void draw(VkCommandBuffer cmd, uint32_t slot, VkExtent2D extent) const;

private:
  Environment environment_;
  AnimatedHead head_;
  OrbitCamera camera_;
  SceneOptions options_;
  std::optional<glm::mat4> viewProj_;
};

// A pinhole camera (focal length and size in pixels, the principal point in
// the middle) looking down its z axis at a head placed at `translation` in
// its space (x right, y down, z ahead, metres: a track's sidecar), the head
// turned by its own FAPs (48-50).
glm::mat4 pinholeViewProj(float focalPx, uint32_t width, uint32_t height, const glm::vec3& translation);

}  // namespace facestyler
