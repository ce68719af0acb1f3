// Stills of a head at rest (bake previews): the animated head with all FAPs
// zero, seen from `yawDegrees` towards the person's left (0 = front).
#pragma once

#include "animation/animation_rig.h"
#include "render/head_assets.h"

namespace facestyler::gpu {
class Context;
}

namespace facestyler {

Image8 renderHeadPreview(gpu::Context& ctx, const HeadAssets& assets, const AnimationRig& rig, float yawDegrees,
                         uint32_t size);

}  // namespace facestyler
