// GPU cylinder baking (thesis 4.3.4, on Vulkan): each view's depth map on the
// GPU, per-vertex per-view weights from it (view_weights.h), then the mesh
// drawn unrolled onto its cylinder with every photograph projected and blended
// by those weights, and the texels no view saw filled by push-pull.
//
// One submission per map: an eighth-size pre-bake is filled by push-pull; the
// full-size map is drawn once (the outermost surface of each texel wins by the
// depth test, the triangles drawn nearest first so hidden ones are rejected
// early; no depth pre-pass), confident texels from the photographs alone, the
// others fading into the filled pre-bake, uncovered texels from it; then read
// back.
// Any number of views: up to 8 per pass, more go through a float accumulation.
#pragma once

#include "projection/cylinder.h"
#include "projection/view_projection.h"
#include "bake/view_weights.h"
#include "gpu/buffer.h"
#include "gpu/gpu_image.h"
#include "image/image.h"
#include "project/lighting_file.h"

#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace facestyler::gpu {
class Context;
}

namespace facestyler {

struct BakeView {
  ViewProjection projection;
  // Sampled, in ShaderRead state, format kBakePhotoFormat: the photograph's
  // sRGB bytes as UNORM (uploadBakePhoto), decoded in the shader.
  const gpu::GpuImage* photo = nullptr;
  // The photograph's alpha is a person mask (0 over the background, fading in
  // at the silhouette): background pixels weigh nothing, and every texel that
  // could meet one fades into the fill.
  bool masked = false;
  // The photograph's light (lighting/light_fit.h), divided out of its colours
  // at each texel's normal, no lower than `shadingFloor`, the result capped at
  // `albedoCap` (linear): the map holds albedo. Flat: the colours as they are.
  ShLight light = ShLight::flat();
  float shadingFloor = 0.0f;
  glm::vec3 albedoCap{4.0f};
  // False: the photograph's alpha is ignored (a bake of what the mask leaves
  // out, such as the clothes under the head).
  bool useMask = true;
};

// Uploads a photograph for baking.
gpu::GpuImage uploadBakePhoto(gpu::Context& ctx, const Image8& photo);

struct BakeSettings {
  uint32_t size = 2048;         // map width and height
  uint32_t depthMapSize = 512;  // per-view visibility map
  float edgeFalloff = 0.02f;    // uv width over which a photo fades out at its border
  float depthBias = 0.004f;     // visibility tolerance, in depth-map units
  // Total raw weight for a texel to count as seen (a view within 60 degrees);
  // grazing views fade into the fill.
  float seenWeight = 0.25f;
  // What no photograph saw fades into this colour (sRGB, 0-1: the person's
  // skin or hair) instead of the average of what was seen.
  std::optional<glm::vec3> fillColour;
};

struct BakeResult {
  // Encoded colour (the square root of linear light: the photographs' albedo
  // where some view saw the texel, the filled pre-bake where none did) and
  // alpha = how sure: 255 where the views saw the texel well, falling through
  // grazing views and the person mask's edge to 0 where nothing did. What is
  // not sure is completed on the CPU (fill/map_completion.h).
  Image8 map;
  VertexWeights weights;        // per vertex of the surface mesh
  std::optional<double> gpuMs;  // depth maps + pre-bake + map + readback, from timestamps
  // 0: the map was drawn in one pass, each triangle with the views that see it;
  // else the passes of 8 views it was accumulated in (some triangle had more).
  uint32_t accumulationPasses = 0;
};

class Baker {
public:
  explicit Baker(gpu::Context& ctx);
  ~Baker();
  Baker(const Baker&) = delete;
  Baker& operator=(const Baker&) = delete;

  // Renders each view's depth map of `occluders` (clip from model: the
  // returned matrices) and reads them back.
  std::vector<DepthMap> renderDepthMaps(const TriangleMesh& occluders, std::span<const BakeView> views, uint32_t size,
                                        double* gpuMs = nullptr);

  // Per-vertex weights of `surface` in each view, hidden where `occluders`
  // (usually the same mesh, plus whatever else hides it) are nearer.
  VertexWeights visibility(const TriangleMesh& surface, const TriangleMesh& occluders, std::span<const BakeView> views,
                           const BakeSettings& settings, double* gpuMs = nullptr);

  // `surface` is drawn into the map; `occluders` decide visibility in each
  // view (or `weights`, from visibility() with the same meshes and views).
  BakeResult bake(const TriangleMesh& surface, const TriangleMesh& occluders, const CylinderProjection& cylinder,
                  std::span<const BakeView> views, const BakeSettings& settings,
                  const VertexWeights* weights = nullptr);

private:
  struct Impl;  // its pipelines, the push-pull fill and the kept images (baker.cpp)
  std::unique_ptr<Impl> impl_;
};

}  // namespace facestyler
