// The talking head on the GPU: skin, eyes and hair with their textures
// (uploaded once), the animation rig (static buffers) and, per frame in
// flight, a small uniform buffer of the 68 FAP values: the only per-frame upload.
#pragma once

#include "animation/animation_rig.h"
#include "fap/high_level.h"
#include "gpu/buffer.h"
#include "gpu/descriptors.h"
#include "gpu/gpu_image.h"
#include "gpu/pipeline.h"
#include "gpu/sampler.h"
#include "gpu/gpu_mesh.h"
#include "lighting/sh.h"
#include "render/head_assets.h"

#include <vector>

namespace facestyler::gpu {
class Context;
}

namespace facestyler {

enum class TextureMode {
  Cached,    // textures live on the GPU (this engine)
  Standard,  // every texture re-uploaded each frame (the classic engine's bottleneck, for benchmarks)
};

class AnimatedHead {
public:
  AnimatedHead(gpu::Context& ctx, const HeadAssets& assets, const AnimationRig& rig, VkFormat colorFormat,
               VkFormat depthFormat, uint32_t framesInFlight);

  // Writes this frame slot's FAP values and the light.
  void update(uint32_t slot, const FapValues& values);
  // The light on the albedo from the next update() on: the photograph's
  // (assets.light), the studio's or flat (lighting/sh.h).
  void setLightMode(LightMode mode);
  LightMode lightMode() const { return lightMode_; }
  const ShLight& light() const { return light_; }
  // Standard texture mode: records the re-upload of every texture (outside a pass).
  void recordTextureUploads(VkCommandBuffer cmd);
  enum Part : uint32_t { Skin = 1, Eyes = 2, Hair = 4, Mouth = 8, Bust = 16, Head = 15, All = 31 };
  // Inside a rendering pass.
  void draw(VkCommandBuffer cmd, uint32_t slot, const glm::mat4& viewProj, bool textured, uint32_t parts = All) const;
  // Replaces the face map (same GPU cache: uploaded once here, never per frame).
  void setFaceMap(const Image8& image);

  glm::vec3 center() const { return center_; }
  float radius() const { return radius_; }
  size_t triangleCount() const;
  size_t textureBytes() const;

private:
  struct Texture {
    gpu::GpuImage image;
    gpu::Buffer staging;  // kept for the standard mode's re-uploads
    VkDescriptorSet set = VK_NULL_HANDLE;
  };
  Texture makeTexture(const Image8& image, uint8_t grey);
  // `image` (a grey square when it is empty) into t's kept staging buffer and a new image.
  void fillTexture(Texture& t, const Image8& image, uint8_t grey);

  gpu::Context& ctx_;
  gpu::Sampler sampler_;
  gpu::DescriptorSetLayout textureLayout_, animationLayout_;
  gpu::DescriptorPool pool_;
  gpu::PipelineLayout layout_;
  gpu::Pipeline pipeline_;     // skin and eyes: back faces culled
  gpu::Pipeline twoSided_;     // the thesis's hair and the mouth: seen from inside too
  gpu::Pipeline blendedHair_;  // the hair shell's soft triangles: its map's alpha blended over the head, last
  bool hairBlended_ = false;
  // The shell's triangles whose texels are all opaque come first (drawn first,
  // like opaque hair), the soft ones (edges, strands) after them.
  uint32_t hairOpaqueIndices_ = 0;
  gpu::GpuMesh skin_, hair_, leftEye_, rightEye_, mouth_, bust_;
  Texture face_, hairTexture_, eye_, mouthTexture_, bustTexture_;
  uint32_t mouthInfluenceBase_ = 0;
  gpu::Buffer rigBuffer_, influenceBuffer_;
  std::vector<gpu::Buffer> frameBuffers_;
  std::vector<VkDescriptorSet> animationSets_;
  ShLight photoLight_ = ShLight::flat(), light_ = ShLight::flat();
  LightMode lightMode_ = LightMode::Photo;
  glm::vec3 center_{0.0f};
  float radius_ = 1.0f;
  size_t triangles_ = 0;
};

}  // namespace facestyler
