// GPU cylinder baking (thesis 4.3.4, on Vulkan): each view's depth map on the
// GPU, per-vertex per-view weights from it (view_weights.h), then the mesh
// drawn unrolled onto its cylinder with every photograph projected and blended
// by those weights, and the texels no view saw filled by push-pull.
// Any number of views (8 per pass).
#pragma once

#include "bake/cylinder.h"
#include "bake/view_projection.h"
#include "bake/view_weights.h"
#include "gpu/buffer.h"
#include "gpu/descriptors.h"
#include "gpu/gpu_image.h"
#include "gpu/pipeline.h"
#include "gpu/sampler.h"
#include "image/image.h"
#include "shader_abi.h"

#include <array>
#include <optional>
#include <span>
#include <vector>

namespace facestyler::gpu {
class Context;
}

namespace facestyler {

struct BakeView {
  ViewProjection projection;
  const gpu::GpuImage* photo = nullptr;  // sampled, in ShaderRead state
};

struct BakeSettings {
  uint32_t size = 2048;          // map width and height
  uint32_t depthMapSize = 1024;  // per-view visibility map
  float edgeFalloff = 0.02f;     // uv width over which a photo fades out at its border
  float depthBias = 0.004f;      // visibility tolerance, in depth-map units
  float seenWeight = 0.07f;      // total raw weight for a texel to count as seen (~ a view within 75 degrees)
};

struct BakeResult {
  Image8 map;  // sRGB colour; alpha 255 where some view saw the texel, 0 where filled
  VertexWeights weights;  // per vertex of the surface mesh
  std::optional<double> gpuMs;  // depth maps + blend + fill + readback, from timestamps
};

class Baker {
public:
  explicit Baker(gpu::Context& ctx);

  // Renders each view's depth map of `occluders` (clip from model: the
  // returned matrices) and reads them back.
  std::vector<DepthMap> renderDepthMaps(const TriangleMesh& occluders, std::span<const BakeView> views,
                                        uint32_t size, double* gpuMs = nullptr);

  // `surface` is drawn into the map; `occluders` (usually the same mesh, plus
  // whatever else hides it) decide visibility in each view.
  BakeResult bake(const TriangleMesh& surface, const TriangleMesh& occluders, const CylinderProjection& cylinder,
                  std::span<const BakeView> views, const BakeSettings& settings);

private:
  gpu::Context& ctx_;
  gpu::Sampler linear_;
  gpu::Buffer srgbTable_;  // sRGB encoding table for the final pass
  gpu::DescriptorSetLayout photoLayout_, twoImageLayout_, firstLayout_, upLayout_, finalLayout_;
  gpu::PipelineLayout depthLayout_, bakeLayout_, twoImagePipelineLayout_, firstPipelineLayout_, upPipelineLayout_,
      finalPipelineLayout_;
  gpu::Pipeline depthPipeline_, bakePrepass_;
  std::array<gpu::Pipeline, FS_BAKE_VIEWS_PER_PASS> firstPass_, laterPass_;  // by view count
  gpu::Pipeline firstPipeline_, downPipeline_, upPipeline_, finalPipeline_;
};

}  // namespace facestyler
