// Stills of a head (bake previews): the animated head at rest (all FAPs zero)
// or posed by `values`, seen from `yawDegrees` towards the person's left (0 = front).
#pragma once

#include "animation/animation_rig.h"
#include "fap/high_level.h"
#include "render/head_assets.h"

#include <span>
#include <vector>

namespace facestyler::gpu {
class Context;
}

namespace facestyler {

Image8 renderHeadPreview(gpu::Context& ctx, const HeadAssets& assets, const AnimationRig& rig, float yawDegrees,
                         uint32_t size, const FapValues& values = {});

// The same from `pitchDegrees` above (negative: from below).
Image8 renderHeadStill(gpu::Context& ctx, const HeadAssets& assets, const AnimationRig& rig, float yawDegrees,
                       float pitchDegrees, uint32_t size, const FapValues& values = {});

// Several stills at rest, one per yaw, from one scene (the pipelines are built once).
std::vector<Image8> renderHeadPreviews(gpu::Context& ctx, const HeadAssets& assets, const AnimationRig& rig,
                                       std::span<const float> yawDegrees, uint32_t size);

}  // namespace facestyler
