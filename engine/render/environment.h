// The environment (thesis 4.6): any image behind the head, scaled to cover the
// viewport keeping its aspect ratio (cropping, never stretching), blurred by
// an adjustable radius. The fit and the blur run on the GPU once per image,
// size or radius (rendered once into an image of the target's format); each
// frame only copies that cached image into the target.
#pragma once

#include "gpu/barrier.h"
#include "gpu/descriptors.h"
#include "gpu/gpu_image.h"
#include "gpu/pipeline.h"
#include "gpu/sampler.h"
#include "image/image.h"

#include <filesystem>

namespace facestyler::gpu {
class Context;
}

namespace facestyler {

class Environment {
public:
  Environment(gpu::Context& ctx, VkFormat colorFormat, VkFormat depthFormat);

  void setImage(const Image8& image);   // uploads once (shrunk to 2048 at most)
  void load(const std::filesystem::path& path);  // throws Error naming the file
  bool hasImage() const { return bool(source_); }
  // Blur radius in pixels of the output (0 = sharp).
  void setBlurRadius(float pixels);
  float blurRadius() const { return blur_; }

  // Re-fits and re-blurs if the image, size or radius changed (records into `cmd`,
  // outside any rendering pass). Returns whether it did work.
  bool prepare(VkCommandBuffer cmd, VkExtent2D viewport);
  // Copies the prepared background into `target` (outside a pass; the image
  // must have TRANSFER_DST usage and the format given at construction). Returns
  // false (and copies nothing) without an image.
  bool copyTo(VkCommandBuffer cmd, VkImage target, gpu::ImageState& targetState) const;

  uint64_t preparedCount() const { return prepared_; }  // how many times the blur ran

private:
  gpu::Context& ctx_;
  gpu::Sampler linear_;
  gpu::DescriptorSetLayout sampleLayout_, fitLayout_, blurLayout_;
  gpu::PipelineLayout drawLayout_, fitPipelineLayout_, blurPipelineLayout_;
  gpu::Pipeline drawPipeline_, fitPipeline_, blurPipeline_;
  gpu::DescriptorPool pool_;
  gpu::GpuImage source_, fitted_, scratch_;
  gpu::GpuImage cached_;  // the finished background at full size, in the target's format
  VkFormat colorFormat_;
  VkDescriptorSet drawSet_ = VK_NULL_HANDLE;
  float blur_ = 8.0f;
  VkExtent2D preparedFor_{0, 0};
  float preparedBlur_ = -1.0f;
  bool dirty_ = true;
  uint64_t prepared_ = 0;
};

}  // namespace facestyler
