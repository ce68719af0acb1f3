// GPU cylinder baking (thesis 4.3.4, on Vulkan): each view's depth map, then
// every view's photograph projected onto the calibrated mesh, weighted and
// blended while the mesh is drawn unrolled onto its cylinder, then the texels
// no view saw filled by push-pull. Any number of views (8 per pass).
#pragma once

#include "bake/cylinder.h"
#include "bake/view_projection.h"
#include "gpu/descriptors.h"
#include "gpu/gpu_image.h"
#include "gpu/pipeline.h"
#include "gpu/sampler.h"
#include "image/image.h"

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
  uint32_t size = 2048;           // face map width and height
  uint32_t depthMapSize = 1024;   // per-view visibility map
  float edgeFalloff = 0.02f;      // uv width over which a photo fades out at its border
  float facingExponent = 2.0f;    // weight = cos(angle)^exponent
  float depthBias = 0.004f;       // visibility test tolerance, in depth-map units
  float seenWeight = 0.07f;       // total weight for a texel to count as seen (~ a view within 75 degrees)
  bool fillHoles = true;
};

struct BakeResult {
  Image8 map;  // sRGB colour; alpha 255 where some view saw the texel, 0 where filled
  std::optional<double> gpuMs;
};

class Baker {
public:
  explicit Baker(gpu::Context& ctx);

  // `surface` is drawn into the map; `occluders` (usually the same mesh, plus
  // whatever else hides it) decide visibility in each view.
  BakeResult bake(const TriangleMesh& surface, const TriangleMesh& occluders, const CylinderProjection& cylinder,
                  std::span<const BakeView> views, const BakeSettings& settings);

private:
  gpu::Context& ctx_;
  gpu::Sampler linear_, nearest_;
  gpu::DescriptorSetLayout bakeSetLayout_, twoImageLayout_, upLayout_, encodeLayout_;
  gpu::PipelineLayout depthLayout_, bakeLayout_, twoImagePipelineLayout_, upPipelineLayout_, encodePipelineLayout_;
  gpu::Pipeline depthPipeline_, bakeFirst_, bakeMore_, initPipeline_, downPipeline_, upPipeline_, encodePipeline_;
};

}  // namespace facestyler
